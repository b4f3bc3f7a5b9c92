#pragma once

#include <rbpf/core/Pose2.h>

#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <memory>
#include <vector>

namespace rbpf::map {
struct GridCells;
class TiledGrid;
}  // namespace rbpf::map

namespace rbpf::filter {

/// How a particle came to be in the current step (shown by the GUI's particle inspector).
enum class ParticleOrigin : std::uint8_t { Proposal, Copy, Crossover, Mutation, Move };

/// Weight class of E18, when the resampler classified the particles this step.
enum class WeightClass : std::uint8_t { None, High, Medium, Low };

/// What the proposal did for a particle at its last update (empty for a motion-only filter).
struct ProposalView {
    static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
    double alpha = kNaN;          ///< motion-model share (E9)
    double match_quality = kNaN;  ///< in [0, 1]
    bool match_failed = false;
    bool has_match = false;  ///< x_hat (E5) and the K-grid half-widths around it (E6)
    Pose2 match;
    double region_linear = 0.0, region_angular = 0.0;
    bool has_gaussian = false;  ///< mu, Sigma of E7
    Pose2 mean;
    std::array<double, 9> cov{};  ///< row-major, (x, y, theta)
};

struct ParticleView {
    Pose2 pose;
    double weight = 0.0;       ///< normalised
    std::size_t ancestor = 0;  ///< index of its parent at the previous step
    ParticleOrigin origin = ParticleOrigin::Proposal;
    WeightClass weight_class = WeightClass::None;
    ProposalView proposal;
};

/// An immutable picture of an engine after a step; safe to hand to another thread.
struct Snapshot {
    std::size_t step = 0;  ///< number of Steps processed
    double timestamp = 0.0;
    /// The best particle's map as MRPT's grid holds it; null in a view snapshot
    /// (Engine::viewSnapshot) of an engine that has `grid` (mapOf() converts it then).
    std::shared_ptr<const rbpf::map::GridCells> map;
    /// The best particle's own grid, sharing its tiles (the grid filters; null for MRPT's RBPF).
    /// A tile that changes later is another tile object: comparing tile pointers finds what
    /// changed since an earlier snapshot.
    std::shared_ptr<const map::TiledGrid> grid;
    std::vector<TimedPose> best_path;  ///< best particle's whole path, one pose per Step
    std::vector<ParticleView> particles;
    std::size_t best_index = 0;
    std::vector<TimedPose> odometry;  ///< odometry pose per Step
};

/// The snapshot's map as MRPT's grid holds it: `map`, or `grid` converted when `map` is null.
std::shared_ptr<const rbpf::map::GridCells> mapOf(const Snapshot& snapshot);

}  // namespace rbpf::filter
