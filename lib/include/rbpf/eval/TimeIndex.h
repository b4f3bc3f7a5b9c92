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

/// How poses of a trajectory are paired with reference poses.
enum class Pairing {
    Time,   ///< each pose with the reference pose nearest in time
    Order,  ///< the i-th with the i-th, where their times agree: the reference's times repeat
};

/// One estimate pose paired with one reference pose.
struct Match {
    std::size_t estimate = 0;
    std::size_t reference = 0;
};

/// Finds the reference pose of each pose of a trajectory that holds one pose per scan of the
/// reference's log, in scan order (an estimate, or the scans of the log itself). By time within
/// `tolerance` seconds; when reference poses share timestamps (some CARMEN logs stamp every scan
/// alike: freiburg-campus 0, infinite-corridor 4294970000) time cannot tell them apart, and the
/// i-th pose pairs with the i-th reference pose where their timestamps agree within `tolerance`.
/// Keeps a reference to `reference`, which must outlive it.
class ReferencePairing {
   public:
    ReferencePairing(const std::vector<TimedPose>& reference, double tolerance);

    Pairing pairing() const { return index_.repeated() > 0 ? Pairing::Order : Pairing::Time; }
    /// Reference poses sharing their timestamp with another.
    std::size_t repeated() const { return index_.repeated(); }
    /// The reference pose for the pose at `position` in its trajectory, stamped `t`;
    /// std::nullopt when there is none.
    std::optional<std::size_t> find(std::size_t position, double t) const;
    /// Every pose of `poses` that has a reference pose, in order.
    std::vector<Match> match(const std::vector<TimedPose>& poses) const;

   private:
    const std::vector<TimedPose>& reference_;
    TimeIndex index_;
    double tolerance_;
};

}  // namespace rbpf::eval
