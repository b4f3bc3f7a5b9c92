#include <rbpf/live/SimulatedBase.h>

#include <cmath>

namespace rbpf::live::kobuki {
namespace {
constexpr double kPi = 3.14159265358979323846;

std::uint16_t ticksAt(std::uint16_t start, double travel_m, double ticks_per_metre) {
    // Encoders count whole ticks; the modulo-2^16 cast gives the firmware's wrap-around.
    const long long ticks = std::llround(std::floor(travel_m * ticks_per_metre));
    return static_cast<std::uint16_t>(static_cast<long long>(start) + ticks);
}
}  // namespace

SimulatedBase::SimulatedBase(double wheelbase, double ticks_per_metre)
    : wheelbase_(wheelbase), ticks_per_metre_(ticks_per_metre) {}

void SimulatedBase::setCommand(const BaseControl& c) {
    command_ = c;
    velocity_ = velocityFromBaseControl(c, wheelbase_);
}

void SimulatedBase::step(double dt) {
    if (!(dt > 0)) return;
    const double v = velocity_.v, w = velocity_.w;
    const double th = pose_.theta;
    if (std::abs(w) < 1e-12) {
        pose_.x += v * dt * std::cos(th);
        pose_.y += v * dt * std::sin(th);
    } else {
        // Exact arc of radius v/w.
        pose_.x += v / w * (std::sin(th + w * dt) - std::sin(th));
        pose_.y += -v / w * (std::cos(th + w * dt) - std::cos(th));
    }
    pose_.theta = wrapAngle(th + w * dt);
    left_travel_ += velocity_.v_left * dt;
    right_travel_ += velocity_.v_right * dt;
}

std::uint16_t SimulatedBase::leftEncoder() const {
    return ticksAt(left_start_, left_travel_, ticks_per_metre_);
}
std::uint16_t SimulatedBase::rightEncoder() const {
    return ticksAt(right_start_, right_travel_, ticks_per_metre_);
}

void SimulatedBase::setEncoders(std::uint16_t left, std::uint16_t right) {
    left_start_ = left;
    right_start_ = right;
    left_travel_ = right_travel_ = 0.0;
}

std::int16_t SimulatedBase::gyroAngleCdeg() const {
    double cdeg = std::remainder(pose_.theta * 180.0 / kPi * 100.0, 36000.0);  // [-18000, 18000]
    long v = std::lround(cdeg);
    if (v >= 18000) v -= 36000;
    return static_cast<std::int16_t>(v);
}

std::int16_t SimulatedBase::gyroRateCdeg() const {
    const long v = std::lround(velocity_.w * 180.0 / kPi * 100.0);
    return static_cast<std::int16_t>(v > 32767 ? 32767 : (v < -32768 ? -32768 : v));
}

}  // namespace rbpf::live::kobuki
