#include <rbpf/live/EncoderOdometry.h>

#include <cmath>

namespace rbpf::live::kobuki {

EncoderOdometry::EncoderOdometry(double ticks_per_metre, double wheelbase)
    : ticks_per_metre_(ticks_per_metre), wheelbase_(wheelbase) {}

Pose2 EncoderOdometry::update(std::uint16_t left_ticks, std::uint16_t right_ticks,
                              std::uint16_t timestamp_ms) {
    last_resumed_ = false;
    if (seeded_ && resume_limit_m_ >= 0.0) return resumeFrom(left_ticks, right_ticks, timestamp_ms);
    if (!seeded_) {
        // Seeding: the first delta is 0, and no state is left uninitialised (HARDWARE.md 1.5).
        seeded_ = true;
        resume_limit_m_ = -1.0;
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

Pose2 EncoderOdometry::resumeFrom(std::uint16_t left_ticks, std::uint16_t right_ticks,
                                  std::uint16_t timestamp_ms) {
    const double limit = resume_limit_m_;
    resume_limit_m_ = -1.0;
    const double d_left = wrapDelta16(left_ticks, last_left_) / ticks_per_metre_;
    const double d_right = wrapDelta16(right_ticks, last_right_) / ticks_per_metre_;
    if (std::abs(d_left) > limit || std::abs(d_right) > limit) {
        seeded_ = false;  // not the counters we knew: start from this reading
        return update(left_ticks, right_ticks, timestamp_ms);
    }
    last_resumed_ = true;
    last_left_ = left_ticks;
    last_right_ = right_ticks;
    last_ts_ = timestamp_ms;  // velocities restart from this reading
    pending_ds_ = pending_dtheta_ = 0.0;
    // The whole outage in one increment: taken as an arc of constant curvature, which a
    // straight-then-turn (ds, 0, dtheta) would cut short on a long curved stretch.
    const double ds = (d_left + d_right) / 2.0;
    const double dtheta = (d_right - d_left) / wheelbase_;
    Pose2 inc{ds, 0.0, wrapAngle(dtheta)};
    if (std::abs(dtheta) > 1e-9) {
        const double r = ds / dtheta;
        inc.x = r * std::sin(dtheta);
        inc.y = r * (1.0 - std::cos(dtheta));
    }
    pose_ = pose_.oplus(inc);
    return inc;
}

}  // namespace rbpf::live::kobuki
