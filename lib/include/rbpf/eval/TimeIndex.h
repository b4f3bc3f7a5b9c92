#pragma once

#include <rbpf/core/Pose2.h>

#include <cstddef>
#include <optional>
#include <vector>

namespace rbpf::eval {

/// Timestamps of a trajectory sorted for lookup: which pose is nearest in time to t.
/// Keeps indices into the trajectory it was built from (which need not be sorted).
class TimeIndex {
   public:
    explicit TimeIndex(const std::vector<TimedPose>& poses);

    /// Index of the pose nearest in time to `t` when |t_pose - t| <= tolerance (seconds);
    /// on a tie the earlier one. std::nullopt when none is that close.
    std::optional<std::size_t> nearest(double t, double tolerance) const;
    /// Poses whose timestamp equals another pose's (0 when time tells every pose apart).
    std::size_t repeated() const { return repeated_; }
    /// Poses stamped exactly `t`.
    std::size_t countAt(double t) const;

   private:
    std::vector<std::pair<double, std::size_t>> sorted_;  ///< (timestamp, index)
    std::size_t repeated_ = 0;
};

/// One estimate pose paired with one reference pose.
struct Match {
    std::size_t estimate = 0;
    std::size_t reference = 0;
};

/// Pairs each estimate pose with the reference pose nearest in time within `tolerance` (s),
/// in estimate order; estimate poses with no such reference pose are left out.
std::vector<Match> matchByTimestamp(const std::vector<TimedPose>& estimate,
                                    const TimeIndex& reference, double tolerance);

}  // namespace rbpf::eval
