#pragma once
// Kobuki differential-drive constants (HARDWARE.md 1.5) and the Base Control mapping between a
// body velocity (v m/s, w rad/s) and the (speed mm/s, radius mm) command fields (HARDWARE.md 1.4).

#include <rbpf/live/KobukiProtocol.h>

namespace rbpf::live::kobuki {

constexpr double kWheelbase = 0.230;            ///< m, wheel separation ("bias")
constexpr double kWheelRadius = 0.035;          ///< m
constexpr double kTicksPerMetre = 11724.41658;  ///< encoder ticks per metre of wheel travel
constexpr double kTickToRad = 0.002436916871363930187454;  ///< wheel radians per tick
/// m: half the round base's 351.5 mm diameter (Kobuki's published dimensions), for collisions.
constexpr double kBaseRadius = 0.176;

/// A body velocity and the wheel rim speeds it implies (m/s, rad/s; left/right along +x).
struct BodyVelocity {
    double v = 0.0;
    double w = 0.0;
    double v_left = 0.0;
    double v_right = 0.0;
};

/// (v, w) -> Base Control as the Kobuki driver computes it: radius 0 for pure translation,
/// radius 1 and the rim speed for rotation in place, otherwise the outer-wheel speed.
/// Both fields saturate at the int16 range.
BaseControl baseControlFromVelocity(double v, double w, double wheelbase = kWheelbase);

/// Base Control -> (v, w) and wheel speeds, as the base executes it (the inverse mapping).
BodyVelocity velocityFromBaseControl(const BaseControl& c, double wheelbase = kWheelbase);

}  // namespace rbpf::live::kobuki
