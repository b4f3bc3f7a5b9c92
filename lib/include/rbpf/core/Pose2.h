#pragma once

#include <cmath>

namespace rbpf {

/// Wraps an angle to (-pi, pi]: an angle within it is returned as it is, one outside it moved by
/// the multiple of 2 pi that brings it in (std::remainder is exact); NaN and infinities give NaN.
/// Every pose the filters compose goes through here, so it must not cost a sine, a cosine and an
/// arc tangent (what atan2(sin a, cos a) takes, and it rounds an angle already in range).
inline double wrapAngle(double a) {
    if (a > -M_PI && a <= M_PI) return a;
    const double r = std::remainder(a, 2.0 * M_PI);  // [-pi, pi]
    return r <= -M_PI ? r + 2.0 * M_PI : r;
}

/// A planar pose (metres, radians), with the SE(2) operators of ALGORITHM.md section 0.
struct Pose2 {
    double x = 0.0;
    double y = 0.0;
    double theta = 0.0;

    /// a (+) b: b expressed in a's frame, composed onto a.
    Pose2 oplus(const Pose2& b) const {
        const double c = std::cos(theta), s = std::sin(theta);
        return {x + c * b.x - s * b.y, y + s * b.x + c * b.y, wrapAngle(theta + b.theta)};
    }
    /// this (-) a: this pose expressed in a's frame.
    Pose2 ominus(const Pose2& a) const { return ominus(a, std::cos(a.theta), std::sin(a.theta)); }
    /// this (-) a, given a's cosine c and sine s: many poses against one a.
    Pose2 ominus(const Pose2& a, double c, double s) const {
        const double dx = x - a.x, dy = y - a.y;
        return {c * dx + s * dy, -s * dx + c * dy, wrapAngle(theta - a.theta)};
    }
    Pose2 inverse() const { return Pose2{}.ominus(*this); }
};

/// Linear interpolation between two poses, theta along the shortest arc; t in [0, 1].
inline Pose2 interpolate(const Pose2& a, const Pose2& b, double t) {
    return {a.x + t * (b.x - a.x), a.y + t * (b.y - a.y),
            wrapAngle(a.theta + t * wrapAngle(b.theta - a.theta))};
}

/// A pose with its time (seconds since the epoch, or log time as written).
struct TimedPose {
    double t = 0.0;
    Pose2 pose;
};

}  // namespace rbpf
