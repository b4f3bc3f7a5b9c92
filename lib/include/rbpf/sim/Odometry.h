#pragma once

#include <rbpf/core/Pose2.h>
#include <rbpf/filter/Random.h>

namespace rbpf::sim {

/// Wheel odometry of a differential-drive robot. Systematic errors: the true wheel radii and
/// wheelbase differ from the nominal ones the odometry computes with (relative errors, e.g.
/// 0.01 = the true value is 1 % larger). Random errors per step, proportional to the motion,
/// with the standard deviations of MotionParams (ALGORITHM.md E1): x/y sigma = srr*|d| +
/// str*|dtheta|, heading sigma = srt*|d| + stt*|dtheta|.
struct OdometryParams {
    double wheelbase = 0.23;  ///< nominal distance between the wheels, m
    double wheel_radius_error_left = 0.0;
    double wheel_radius_error_right = 0.0;
    double wheelbase_error = 0.0;
    double srr = 0.02, srt = 0.01, str = 0.005, stt = 0.02;
    /// Gyro: when enabled, the reported heading is an absolute heading with Gaussian noise of
    /// `gyro_noise` rad (and no drift), replacing the wheels' heading.
    bool gyro = false;
    double gyro_noise = 0.002;
};

/// Integrates simulated odometry along a true path. Not thread-safe.
class OdometrySimulator {
   public:
    /// `start`: the odometry pose reported at the first true pose, whose world heading is
    /// `true_start_heading` (the gyro reports headings in the odometry frame).
    OdometrySimulator(const OdometryParams& params, const Pose2& start, double true_start_heading);

    /// The robot moved by `piece` (robot frame increment) as one motion primitive: a pure
    /// rotation, a pure translation or an arc. Accumulates the wheels' (miscalibrated) view of
    /// it; no random error is added here.
    void addMotion(const Pose2& piece);
    /// Ends a step (one scan): adds the step's random error and returns the odometry pose.
    /// `true_heading` (world frame) feeds the gyro when enabled.
    Pose2 endStep(double true_heading, filter::Random& rng);

    const Pose2& pose() const { return pose_; }

   private:
    OdometryParams p_;
    Pose2 pose_;                             ///< odometry pose at the last endStep
    Pose2 step_;                             ///< the wheels' increment since then, robot frame
    double travelled_ = 0.0, turned_ = 0.0;  ///< |d| and |dtheta| of the step, true motion
    double heading_offset_ = 0.0;            ///< odometry frame heading minus world heading
};

/// Throws ConfigError naming the option when a parameter is out of range.
void validate(const OdometryParams& params);

}  // namespace rbpf::sim
