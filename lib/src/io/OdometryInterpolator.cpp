#include <rbpf/io/OdometryInterpolator.h>

#include <algorithm>

namespace rbpf::io {

void OdometryInterpolator::addOdometry(const TimedPose& checked, std::size_t line) {
    const TimedPose record = guard_ ? guard_->odometry(checked, line) : checked;
    ++odometry_count_;
    if (!odometry_.empty() && record.t < odometry_.back().t) {
        // The log's clock stepped back (intel's ODOM lines do, 4 times). The scans read so far
        // belong to the old time line: they take their odometry from it now, and the new
        // record starts a new one, so the scans that follow pair with the records around them.
        for (Step& s : pending_)
            if (!s.has_odometry) {
                s.odometry = poseAt(s.timestamp);
                s.has_odometry = true;
            }
        odometry_.clear();
    }
    odometry_.push_back(record);
}

void OdometryInterpolator::addScan(Step step, std::size_t line) {
    if (guard_) guard_->scan(step, line);
    pending_.push_back(std::move(step));
}

bool OdometryInterpolator::hasReady() const {
    if (pending_.empty()) return false;
    if (pending_.front().has_odometry) return true;  // it came with its own
    if (finished_ || pending_.size() > max_pending_) return true;
    return !odometry_.empty() && odometry_.back().t >= pending_.front().timestamp;
}

Pose2 OdometryInterpolator::poseAt(double t) const {
    // Of records that share a time, the latest read counts (logs that stamp every message
    // alike, such as freiburg-campus converted to a rawlog, pair each scan with the odometry
    // read just before it).
    if (t < odometry_.front().t) return odometry_.front().pose;
    if (t >= odometry_.back().t) return odometry_.back().pose;
    // First record strictly after t; its predecessor is the latest at or before t.
    const auto b = std::upper_bound(odometry_.begin(), odometry_.end(), t,
                                    [](double v, const TimedPose& r) { return v < r.t; });
    const auto a = b - 1;
    const double span = b->t - a->t;
    const double u = span > 0.0 ? (t - a->t) / span : 1.0;
    return interpolate(a->pose, b->pose, u);
}

std::optional<Step> OdometryInterpolator::pop() {
    if (!hasReady()) return std::nullopt;
    Step step = std::move(pending_.front());
    pending_.pop_front();
    step.index = next_index_++;
    if (step.has_odometry) return step;
    step.has_odometry = !odometry_.empty();
    if (step.has_odometry) {
        step.odometry = poseAt(step.timestamp);
        // Records before the bracket of this scan are no longer needed (scans come in order).
        while (odometry_.size() > 1 && odometry_[1].t <= step.timestamp) odometry_.pop_front();
    }
    return step;
}

}  // namespace rbpf::io
