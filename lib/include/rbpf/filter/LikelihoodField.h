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
};

/// Scan endpoints in the robot frame (sensor pose applied), decimated: built once per scan.
struct ScanPoints {
    std::vector<double> x, y;
    std::size_t size() const { return x.size(); }
};

/// A lattice of poses: every x of `x` with every y of `y` and every heading of `theta`. Pose n
/// is (x[i], y[j], theta[k]) with n = (i * y.size() + j) * theta.size() + k.
struct PoseLattice {
    std::vector<double> x, y, theta;
    std::size_t size() const { return x.size() * y.size() * theta.size(); }
    /// Every pose, in that order.
    std::vector<Pose2> poses() const;
};

/// E2 evaluated on a TiledGrid: for each point placed with the pose, the distance d between the
/// centre of its cell and the centre of the nearest occupied cell (p > 0.5) within
/// max_corr_dist, as MRPT measures it (so L is piecewise constant at the grid resolution), then
/// lambda * sum log(z_hit exp(-d^2 / (2 sigma^2)) + z_random / z_max).
/// The grid must have the field's resolution.
/// Immutable after construction; thread-safe; no allocation per evaluation (the lattice form and
/// pointTerms size the caller's `out`, and the lattice form once per thread its own scratch
/// rows). Every form keeps, per thread, the distances it found for the cells of the last grid
/// content it read (TiledGrid::contentId): the poses a proposal tries on one map put their
/// points in the same cells again and again. The terms are the same with or without it.
class LikelihoodField {
   public:
    LikelihoodField(const LikelihoodParams& params, double resolution);

    /// Valid beams up to `max_range` metres (<= 0: no limit), every `decimation`-th.
    ScanPoints prepare(const io::Scan& scan, double max_range) const;

    /// lambda * log p(z | m, x), the log of L(x) in E2.
    double logLikelihood(const map::TiledGrid& grid, const ScanPoints& points,
                         const Pose2& pose) const;
    /// logLikelihood at every pose of `lattice`, out[n] for pose n: the same numbers, computed
    /// with each point's cell column found once per x and heading and its row once per y and
    /// heading, and one term taken for the lattice's poses that put the point in the same cell.
    void logLikelihood(const map::TiledGrid& grid, const ScanPoints& points,
                       const PoseLattice& lattice, std::vector<double>& out) const;
    /// logLikelihood at the four poses one `step` along x and along y from `pose`, at its
    /// heading: out[0] at (x + step, y), out[1] at (x - step, y), out[2] at (x, y + step),
    /// out[3] at (x, y - step), the moves a hill climb tries. The same numbers as four
    /// single-pose calls, with each point's cells at `pose` found once, and one term taken for
    /// the moves that leave a point in its cell at `pose` (most, once the step is below a cell).
    void logLikelihoodOfSteps(const map::TiledGrid& grid, const ScanPoints& points,
                              const Pose2& pose, double step, std::array<double, 4>& out) const;
    /// The untempered term of every point placed with `pose`, out[k] for point k: the terms
    /// logLikelihood adds, found as it finds them.
    void pointTerms(const map::TiledGrid& grid, const ScanPoints& points, const Pose2& pose,
                    std::vector<double>& out) const;
    /// The untempered term of one world point.
    double pointTerm(const map::TiledGrid& grid, double wx, double wy) const;
    /// The term of a point whose nearest obstacle is `d` metres away (d >= max: the miss value).
    double termAtDistance(double d) const;

    const LikelihoodParams& params() const { return p_; }

   private:
    struct Offset {
        int dx, dy;
        double term;
    };

    class CellMemo;
    /// Calls sink(k, term) for every point k placed with `pose`, in order: the single-pose
    /// loop both logLikelihood and pointTerms run.
    template <class Sink>
    void eachTerm(const map::TiledGrid& grid, const ScanPoints& points, const Pose2& pose,
                  const Sink& sink) const;
    /// The calling thread's cell memo, made on its first use and bound to `grid`'s content and
    /// this field (CellMemo::bind); every form reads it.
    CellMemo& memoFor(const map::TiledGrid& grid) const;
    /// The term of cell (cx, cy) from `memo`, or found (nearestD2) and kept there.
    double memoTerm(CellMemo& memo, const map::TiledGrid& grid, int cx, int cy) const;

    /// dx^2 + dy^2 (cells) to the nearest occupied cell within the search window of cell
    /// (cx, cy); when there is none, a value beyond the window (termOfD2: the miss value).
    int nearestD2(const map::TiledGrid& grid, int cx, int cy) const;
    /// nearestD2 by testing each offset's cell, for radii beyond what a window of 32-bit rows
    /// holds (kMaxWindowRadius).
    int nearestD2CellByCell(const map::TiledGrid& grid, int cx, int cy) const;
    double termOfD2(int d2) const {
        return static_cast<unsigned>(d2) < term_by_d2_.size()
                   ? term_by_d2_[static_cast<std::size_t>(d2)]
                   : miss_term_;
    }

    static constexpr int kNone = 0x7fffffff;

    /// Windows up to (2 * 15 + 1) cells wide are tested a row at a time (Tile::occupied).
    static constexpr int kMaxWindowRadius = 15;

    LikelihoodParams p_;
    std::vector<Offset> offsets_;     ///< within max_corr_dist, nearest first
    int radius_ = 0;                  ///< cells: the largest |dx| or |dy| of offsets_
    std::vector<double> term_by_d2_;  ///< term by dx^2 + dy^2 (cells); miss beyond the radius
    double miss_term_;
    std::uint64_t id_;  ///< unique per construction; a copy has the same terms and keeps it
};

}  // namespace rbpf::filter
