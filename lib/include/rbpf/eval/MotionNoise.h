#pragma once

#include <rbpf/core/Pose2.h>
#include <rbpf/filter/MotionModel.h>

#include <cstddef>
#include <vector>

namespace rbpf::eval {

/// How a log's odometry compares with a motion model (ALGORITHM.md E1), scored on the
/// increments the filter would see: from one update to the next, where an update comes once the
/// odometry has travelled `linear_update` m or turned `angular_update` rad (summed over its
/// poses, as RbpfEngine does). For each increment u of the odometry and d of the reference
/// over the same poses, the error is e = (d.x - u.x, d.y - u.y, wrap(d.theta - u.theta)), and
/// it is divided by E1's sigmas for u.
struct MotionNoiseFit {
    std::size_t increments = 0;  ///< increments scored
    std::size_t unmatched = 0;   ///< odometry poses with no reference pose (skipped)
    /// RMS of e / sigma per axis and over all three. E1 with every sigma (floors included)
    /// multiplied by `all` is the maximum-likelihood fit of that family to the increments:
    /// 1 means the model is as wide as the odometry's error, 0.3 three times too wide.
    double x = 0.0, y = 0.0, theta = 0.0, all = 0.0;
};

/// Pairs `odometry` (one pose per scan, in scan order) with `reference` as the ATE does
/// (ReferencePairing, within `tolerance` seconds) and scores every increment. No increments
/// (too little motion, or nothing paired) gives increments = 0 and NaN ratios.
MotionNoiseFit fitMotionNoise(const std::vector<TimedPose>& odometry,
                              const std::vector<TimedPose>& reference,
                              const filter::MotionParams& motion, double linear_update,
                              double angular_update, double tolerance = 1e-3);

}  // namespace rbpf::eval
