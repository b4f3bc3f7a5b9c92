#pragma once

#include <rbpf/core/Pose2.h>
#include <rbpf/eval/TrajectoryIO.h>

#include <cstddef>
#include <vector>

namespace rbpf::eval {

/// Kummerle et al. (2009) relative error over a set of relations: mean and standard deviation
/// (population, 1/N) of |e_translation| in metres and |e_rotation| in degrees. NaN when no
/// relation could be evaluated.
struct RelativeErrorResult {
    double translation_mean = 0.0;
    double translation_std = 0.0;
    double rotation_mean_deg = 0.0;
    double rotation_std_deg = 0.0;
    std::size_t count = 0;      ///< relations evaluated
    std::size_t unmatched = 0;  ///< relations whose t1 or t2 has no estimate pose within tolerance
    std::size_t ambiguous = 0;  ///< relations whose t1 or t2 stamps several estimate poses
};

/// The error of one relation: e = d*^-1 (+) d with d = x_i^-1 (+) x_j (ALGORITHM.md section 0).
Pose2 relationError(const Pose2& x_i, const Pose2& x_j, const Pose2& reference_delta);

/// Scores `estimate` on `relations`, looking up the poses at t1 and t2 by nearest timestamp
/// within `tolerance` seconds. A relation whose pose is one of several the estimate stamps
/// with that same time cannot be placed: it is counted as ambiguous, not scored.
RelativeErrorResult computeRelativeError(const std::vector<TimedPose>& estimate,
                                         const std::vector<Relation>& relations,
                                         double tolerance = 1e-3);

}  // namespace rbpf::eval
