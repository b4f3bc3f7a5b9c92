#include <rbpf/live/EncoderOdometry.h>

namespace rbpf::live::kobuki {

EncoderOdometry::EncoderOdometry(double ticks_per_metre, double wheelbase)
    : ticks_per_metre_(ticks_per_metre), wheelbase_(wheelbase) {}

Pose2 EncoderOdometry::update(std::uint16_t left_ticks, std::uint16_t right_ticks,
                              std::uint16_t timestamp_ms) {
    if (!seeded_) {
        // Seeding: the first delta is 0, and no state is left uninitialised (HARDWARE.md 1.5).
        seeded_ = true;
        last_left_ = left_ticks;
        last_right_ = right_ticks;
        last_ts_ = timestamp_ms;
        pending_ds_ = pending_dtheta_ = 0.0;
        v_ = w_ = 0.0;
        return Pose2{};
    }
    const double d_left = wrapDelta16(left_ticks, last_left_) / ticks_per_metre_;
    const double d_right = wrapDelta16(right_ticks, last_right_) / ticks_per_metre_;
    last_left_ = left_ticks;
    last_right_ = right_ticks;

    // Differential-drive increment: ds = (dL + dR) / 2, dtheta = (dR - dL) / b.
    const Pose2 inc{(d_left + d_right) / 2.0, 0.0, wrapAngle((d_right - d_left) / wheelbase_)};
    pose_ = pose_.oplus(inc);

    pending_ds_ += inc.x;
    pending_dtheta_ += inc.theta;
    const std::int16_t dt_ms = wrapDelta16(timestamp_ms, last_ts_);
    if (dt_ms > 0) {
        v_ = pending_ds_ / (dt_ms / 1000.0);
        w_ = pending_dtheta_ / (dt_ms / 1000.0);
        pending_ds_ = pending_dtheta_ = 0.0;
        last_ts_ = timestamp_ms;
    }
    return inc;
}

}  // namespace rbpf::live::kobuki
