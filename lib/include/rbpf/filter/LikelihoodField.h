#pragma once

#include <rbpf/core/Pose2.h>
#include <rbpf/io/Scan.h>
#include <rbpf/map/TiledGrid.h>

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace rbpf::filter {

/// Likelihood-field (MRPT "Thrun") observation model options (ALGORITHM.md E2, section 11).
struct LikelihoodParams {
    double std_hit = 0.075;  ///< sigma_hit, m
    double z_hit = 0.95;
    double z_random = 0.05;
    double z_max = 81.0;         ///< range of the uniform "random" term, m (MRPT LF_maxRange)
    double max_corr_dist = 0.3;  ///< nearest-obstacle search radius, m
    int decimation = 3;          ///< use every n-th valid beam
    double lambda = 1.0;         ///< tempering exponent, one value everywhere (E2)
    /// false: d between cell centres (MRPT; L piecewise constant at the resolution). true: d from
    /// the point's exact position to the nearest occupied cell's centre (continuous in the pose).
    bool subcell = false;
    /// true: d from the point itself to the mean of the beam endpoints that fell in the nearest
    /// occupied cell (GMapping's cell.mean(); the grid must keep hit means, else cell centres).
    bool hit_means = false;
    /// true: an occupied cell counts for a point only when the cell at the same offset from a
    /// point sqrt(2) cells back along the beam is not occupied (GMapping's free-cell test), so a
    /// beam does not match the far side of a wall it would have crossed.
    bool free_check = false;
};

/// Scan endpoints in the robot frame (sensor pose applied), decimated: built once per scan.
struct ScanPoints {
    std::vector<double> x, y;
    std::vector<double> free_x, free_y;  ///< sqrt(2) cells back along each beam (free_check)
    std::size_t size() const { return x.size(); }
};

/// E2 evaluated on a TiledGrid: for each point placed with the pose, the distance d to the
/// nearest occupied cell (p > 0.5) within max_corr_dist, then
/// lambda * sum log(z_hit exp(-d^2 / (2 sigma^2)) + z_random / z_max).
/// subcell = false: d is measured between cell centres (the point's cell centre to the
/// obstacle's) as MRPT does, so L is piecewise constant at the grid resolution.
/// subcell = true: d is measured from the point itself to the obstacle cell's centre, so L is
/// continuous in the pose; the term then comes from a table in d^2 (linear interpolation,
/// error < 5e-7 in log units). hit_means = true: as subcell, but to the mean endpoint of the
/// occupied cell (TiledGrid hit means), so walls are placed to a fraction of a cell.
/// free_check = true (any of the above): an occupied cell is skipped for a point when the cell
/// at the same offset from the point's free companion (ScanPoints::free_x/y) is occupied.
/// The grid must have the field's resolution.
/// Immutable after construction; thread-safe; no allocation per evaluation.
class LikelihoodField {
   public:
    LikelihoodField(const LikelihoodParams& params, double resolution);

    /// Valid beams up to `max_range` metres (<= 0: no limit), every `decimation`-th.
    ScanPoints prepare(const io::Scan& scan, double max_range) const;

    /// lambda * log p(z | m, x), the log of L(x) in E2.
    double logLikelihood(const map::TiledGrid& grid, const ScanPoints& points,
                         const Pose2& pose) const;
    /// The untempered term of one world point (no free-cell test).
    double pointTerm(const map::TiledGrid& grid, double wx, double wy) const;
    /// The untempered term of point k placed with `pose` (c, s: its cosine and sine), with the
    /// free-cell test when enabled.
    double pointTerm(const map::TiledGrid& grid, const ScanPoints& points, std::size_t k,
                     const Pose2& pose, double c, double s) const;
    /// The term of a point whose nearest obstacle is `d` metres away (d >= max: the miss value).
    double termAtDistance(double d) const;

    const LikelihoodParams& params() const { return p_; }

   private:
    struct Offset {
        int dx, dy;
        double term;
    };
    /// A cell offset for the sub-cell search: `lower2` bounds from below the squared distance
    /// (cells^2) from any point of one sub-cell bin to the offset cell's centre.
    struct SubOffset {  // 8 bytes, so the 16 lists stay in L1
        float lower2;
        std::int16_t dx, dy;
    };
    /// A cell of the free-cell test: the cell of the point's free companion (free_check).
    struct FreeCell {
        int x, y;
    };
    void buildSubcell();
    /// The untempered term of a world point by the configured distance (centre, sub-cell or hit
    /// means), with the free-cell test when `free` is given.
    double term(const map::TiledGrid& grid, double wx, double wy, const FreeCell* free) const;
    double pointTermCentre(const map::TiledGrid& grid, double wx, double wy,
                           const FreeCell* free) const;
    double pointTermSubcell(const map::TiledGrid& grid, double wx, double wy,
                            const FreeCell* free) const;
    /// The term at squared distance `d2` (m^2) from the table; >= max_corr_dist^2: the miss value.
    double termAtSquaredDistance(double d2) const;

    LikelihoodParams p_;
    double resolution_;
    double inv_resolution_;
    std::vector<Offset> offsets_;  ///< within max_corr_dist, nearest first
    double miss_term_;
    static constexpr int kMaxSubBins = 4;  ///< sub-cell search: bins per cell side, at most
    int sub_bins_ = 1;                     ///< bins per cell side (1 for huge search radii)
    std::vector<SubOffset> sub_offsets_;   ///< per bin: lower2 < (max_corr_dist/res)^2, ascending
    std::array<std::size_t, kMaxSubBins * kMaxSubBins> bin_end_{};  ///< end of each bin's list
    double limit2_cells_ = 0.0;       ///< (max_corr_dist / resolution)^2
    std::vector<double> term_table_;  ///< subcell: term at d^2 = k * table_step_, k = 0..n
    double inv_table_step_ = 0.0;     ///< 1 / table_step_ (m^-2); 0 when max_corr_dist = 0
};

}  // namespace rbpf::filter
