#pragma once
// The kinematics of a simulated Kobuki base: executes Base Control commands (HARDWARE.md 1.4,
// the inverse mapping), integrates the exact ground-truth pose, and keeps 16-bit encoders and
// the gyro heading as the firmware would report them. No I/O and no threads, so a simulated
// world can step it directly; SimulatedKobuki wraps it behind a pseudo-terminal.

#include <rbpf/core/Pose2.h>
#include <rbpf/live/KobukiKinematics.h>

#include <cstdint>

namespace rbpf::live::kobuki {

class SimulatedBase {
   public:
    explicit SimulatedBase(double wheelbase = kWheelbase, double ticks_per_metre = kTicksPerMetre);

    /// The command executed from now on (it stays in force until replaced).
    void setCommand(const BaseControl& c);
    const BaseControl& command() const { return command_; }
    const BodyVelocity& velocity() const { return velocity_; }

    /// Advances by dt seconds at the commanded velocity (exact arc integration). Walls are the
    /// caller's: SimulatedKobuki stops the steps at a contact.
    void step(double dt);

    /// Ground truth, metres and radians, in the frame the base started in.
    const Pose2& pose() const { return pose_; }
    void setPose(const Pose2& p) { pose_ = p; }

    /// Encoder readings as sent in Basic Sensor Data (start values wrap at 65536).
    std::uint16_t leftEncoder() const;
    std::uint16_t rightEncoder() const;
    void setEncoders(std::uint16_t left, std::uint16_t right);

    /// Gyro heading in 0.01 deg wrapped to [-18000, 18000), and yaw rate in 0.01 deg/s.
    std::int16_t gyroAngleCdeg() const;
    std::int16_t gyroRateCdeg() const;

    /// Wheel travel since construction (m), for tests.
    double leftTravel() const { return left_travel_; }
    double rightTravel() const { return right_travel_; }

   private:
    double wheelbase_;
    double ticks_per_metre_;
    BaseControl command_;
    BodyVelocity velocity_;
    Pose2 pose_;
    double left_travel_ = 0.0, right_travel_ = 0.0;
    std::uint16_t left_start_ = 0, right_start_ = 0;
};

}  // namespace rbpf::live::kobuki
