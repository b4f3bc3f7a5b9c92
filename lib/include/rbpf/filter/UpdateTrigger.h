#pragma once

#include <rbpf/core/Pose2.h>

#include <cmath>

namespace rbpf::filter {

/// When a filter update is due (GMapping's linearUpdate / angularUpdate): once the odometry has
/// travelled `linear` m or turned `angular` rad, each summed over its increments since the last
/// update. RbpfEngine decides its updates with it, and `rbpf eval --motion-noise` scores the same
/// increments.
class UpdateTrigger {
   public:
    UpdateTrigger() = default;
    UpdateTrigger(double linear, double angular) : linear_(linear), angular_(angular) {}

    /// Adds one odometry increment (robot frame) since the last call.
    void add(const Pose2& increment) {
        travelled_ += std::hypot(increment.x, increment.y);
        turned_ += std::fabs(increment.theta);
    }
    bool due() const { return travelled_ >= linear_ || turned_ >= angular_; }
    /// Called at each update: the sums start again from zero.
    void reset() { travelled_ = turned_ = 0.0; }
    double travelled() const { return travelled_; }
    double turned() const { return turned_; }
    /// Sets the sums since the last update (a saved run resumed).
    void setSums(double travelled, double turned) {
        travelled_ = travelled;
        turned_ = turned;
    }

   private:
    double linear_ = 0.0, angular_ = 0.0;
    double travelled_ = 0.0;  ///< m since the last update
    double turned_ = 0.0;     ///< rad since the last update
};

}  // namespace rbpf::filter
