#include <rbpf/live/KobukiKinematics.h>

#include <cmath>
#include <limits>

namespace rbpf::live::kobuki {
namespace {

std::int16_t bound(double x) {
    constexpr double lo = std::numeric_limits<std::int16_t>::min();
    constexpr double hi = std::numeric_limits<std::int16_t>::max();
    if (!(x == x)) return 0;  // NaN
    return std::int16_t(std::lround(x < lo ? lo : (x > hi ? hi : x)));
}

}  // namespace

BaseControl baseControlFromVelocity(double v, double w, double wheelbase) {
    const double half_b_mm = 1000.0 * wheelbase / 2.0;
    BaseControl c;
    if (std::abs(w) < 1e-4) {  // pure translation
        c.speed_mm_s = bound(1000.0 * v);
        c.radius_mm = 0;
        return c;
    }
    const double radius_mm = 1000.0 * v / w;
    if (std::abs(v) < 1e-9 || std::abs(radius_mm) <= 1.0) {  // rotation in place: rim speed
        c.speed_mm_s = bound(half_b_mm * w);
        c.radius_mm = 1;
        return c;
    }
    // General case: the speed field is the outer wheel's speed.
    c.speed_mm_s = bound(radius_mm > 0 ? (radius_mm + half_b_mm) * w : (radius_mm - half_b_mm) * w);
    c.radius_mm = bound(radius_mm);
    return c;
}

BodyVelocity velocityFromBaseControl(const BaseControl& c, double wheelbase) {
    BodyVelocity out;
    const double s = c.speed_mm_s / 1000.0;
    const double r = c.radius_mm / 1000.0;
    if (c.radius_mm == 0) {
        out.v = s;
    } else if (c.radius_mm == 1 || c.radius_mm == -1) {
        out.w = 2.0 * s / wheelbase;
    } else {
        out.w = s / (r + (r > 0 ? 1.0 : -1.0) * wheelbase / 2.0);
        out.v = out.w * r;
    }
    out.v_left = out.v - out.w * wheelbase / 2.0;
    out.v_right = out.v + out.w * wheelbase / 2.0;
    return out;
}

}  // namespace rbpf::live::kobuki
