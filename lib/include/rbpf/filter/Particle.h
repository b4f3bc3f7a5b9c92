#pragma once

#include <rbpf/core/Pose2.h>
#include <rbpf/filter/Snapshot.h>
#include <rbpf/map/TiledGrid.h>

#include <Eigen/Core>

#include <cmath>
#include <cstddef>
#include <limits>
#include <memory>
#include <vector>

namespace rbpf::filter {

/// One pose of a particle's path, linked to its predecessor: paths of particles that share a
/// history share their nodes. Long chains are destroyed iteratively (no deep recursion).
class PathNode {
   public:
    PathNode(const TimedPose& pose, std::shared_ptr<const PathNode> parent);
    ~PathNode();
    PathNode(const PathNode&) = delete;
    PathNode& operator=(const PathNode&) = delete;

    const TimedPose& pose() const { return pose_; }
    const std::shared_ptr<const PathNode>& parent() const { return parent_; }
    std::size_t length() const { return length_; }  ///< nodes from the root to this one

    /// The whole path, oldest first.
    static std::vector<TimedPose> toVector(const std::shared_ptr<const PathNode>& tail);

   private:
    TimedPose pose_;
    mutable std::shared_ptr<const PathNode> parent_;  ///< released iteratively by ~PathNode
    std::size_t length_;
};

/// What a proposal reports for one particle and step (means of these go to StepStats), plus
/// the Gaussian it built (E7) when it built one, for resamplers that mutate with it (E25).
struct ProposalInfo {
    static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
    double alpha = kNaN;          ///< motion-model share used (E9); NaN: not a mixture
    double match_quality = kNaN;  ///< scan-match quality in [0, 1]; NaN: no matching
    bool match_failed = false;
    bool has_match = false;  ///< x_hat found (E5); the K grid spans x_hat +- the ranges (E6)
    Pose2 match;
    double region_linear = 0.0, region_angular = 0.0;  ///< R_l (m), R_a (rad)
    bool has_gaussian = false;
    Pose2 mean;                                     ///< mu of E7 (world frame)
    Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();  ///< Sigma of E7 (x, y, theta)
    double log_target = kNaN;  ///< log tau(x_t) = log L + log p_mot, when computed (E26)
};

/// A particle of the grid RBPF. Copying is cheap: the map shares tiles (copy-on-write) and the
/// path shares nodes, so a resampler deep-copies a particle by plain assignment.
struct Particle {
    Pose2 pose;       ///< x_t (after the proposal); x_{t-1} before it
    Pose2 prev_pose;  ///< x_{t-1}, set by the engine before the proposal runs
    double log_weight = 0.0;
    map::TiledGrid map;
    std::shared_ptr<const PathNode> path;  ///< tail of the path (one node per Step)
    std::size_t ancestor = 0;              ///< index of its parent at the previous step
    ParticleOrigin origin = ParticleOrigin::Proposal;
    WeightClass weight_class = WeightClass::None;
    ProposalInfo info;  ///< this step's proposal report
    /// Between updates: true once a skipped scan moved the pose (Proposal::refine); `track` is
    /// then the particle's current pose. False: it is `pose` moved by odometry since the update.
    bool tracked = false;
    Pose2 track;

    explicit Particle(double resolution = 0.05, double max_extent = 0.0)
        : map(resolution, max_extent) {}
};

}  // namespace rbpf::filter
