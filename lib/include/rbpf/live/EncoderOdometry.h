#pragma once
// Dead reckoning from the Kobuki's 16-bit wheel encoders (HARDWARE.md 1.5): signed 16-bit
// tick deltas (so wrap-around in either direction is handled), ds = mean wheel travel,
// dtheta = (dR - dL) / b, pose <- pose (+) (ds, 0, dtheta). The first reading only seeds.

#include <rbpf/core/Pose2.h>
#include <rbpf/live/KobukiKinematics.h>

#include <cstdint>

namespace rbpf::live::kobuki {

class EncoderOdometry {
   public:
    explicit EncoderOdometry(double ticks_per_metre = kTicksPerMetre,
                             double wheelbase = kWheelbase);

    /// Feeds one Basic Sensor Data reading; returns the robot-frame increment (ds, 0, dtheta)
    /// it implied (after resume(): the arc over the whole outage) (zero for the seeding reading).
    /// Velocities update when the firmware timestamp changed.
    Pose2 update(std::uint16_t left_ticks, std::uint16_t right_ticks, std::uint16_t timestamp_ms);

    /// The next reading seeds again (no jump after an encoder reset).
    void reseed() { seeded_ = false; }
    /// After a reconnect: the next reading continues from the last one seen (the base kept
    /// counting while the link was down) when neither wheel moved more than `max_travel_m`
    /// since; otherwise (the base was power-cycled, or the counters may have wrapped) it seeds.
    void resume(double max_travel_m) { resume_limit_m_ = max_travel_m; }
    /// Whether the last update() was the first after resume() and continued (not seeded).
    bool lastUpdateResumed() const { return last_resumed_; }

    const Pose2& pose() const { return pose_; }
    void setPose(const Pose2& p) { pose_ = p; }
    double v() const { return v_; }  ///< m/s, from the last timestamped increment
    double w() const { return w_; }  ///< rad/s
    bool seeded() const { return seeded_; }

   private:
    Pose2 resumeFrom(std::uint16_t left_ticks, std::uint16_t right_ticks,
                     std::uint16_t timestamp_ms);

    double ticks_per_metre_;
    double wheelbase_;
    bool seeded_ = false;
    double resume_limit_m_ = -1.0;  // < 0: no resume pending
    bool last_resumed_ = false;
    std::uint16_t last_left_ = 0, last_right_ = 0, last_ts_ = 0;
    double pending_ds_ = 0.0, pending_dtheta_ = 0.0;  // travel since the timestamp last changed
    Pose2 pose_;
    double v_ = 0.0, w_ = 0.0;
};

/// Signed difference of two 16-bit counters, valid while |delta| < 32768.
inline std::int16_t wrapDelta16(std::uint16_t current, std::uint16_t last) {
    return static_cast<std::int16_t>(static_cast<std::uint16_t>(current - last));
}

}  // namespace rbpf::live::kobuki
