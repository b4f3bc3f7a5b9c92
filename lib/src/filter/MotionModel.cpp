#include <rbpf/filter/MotionModel.h>

#include <cmath>

namespace rbpf::filter {

MotionModel::Sigmas MotionModel::sigmas(const Pose2& u) const {
    // ALGORITHM.md E1 (GMapping drawFromMotion), with sxy = 0.3 srr and the floors added.
    const double sxy = 0.3 * p_.srr;
    const double ax = std::fabs(u.x), ay = std::fabs(u.y), at = std::fabs(u.theta);
    return {p_.srr * ax + p_.str * at + sxy * ay + p_.sigma0,
            p_.srr * ay + p_.str * at + sxy * ax + p_.sigma0,
            p_.stt * at + p_.srt * std::sqrt(u.x * u.x + u.y * u.y) + p_.sigma0_theta};
}

Pose2 MotionModel::sample(const Pose2& prev, const Pose2& u, Random& rng) const {
    const Sigmas s = sigmas(u);
    const double ex = rng.normal() * s.x;
    const double ey = rng.normal() * s.y;
    const double et = rng.normal() * s.theta;
    return prev.oplus({u.x + ex, u.y + ey, u.theta + et});
}

MotionModel::Density MotionModel::density(const Pose2& prev, const Pose2& u) const {
    Density d;
    d.prev_ = prev;
    d.u_ = u;
    d.s_ = sigmas(u);
    d.cos_ = std::cos(prev.theta);
    d.sin_ = std::sin(prev.theta);
    d.log_norm_ = std::log(d.s_.x * d.s_.y * d.s_.theta);
    return d;
}

double MotionModel::Density::operator()(const Pose2& x) const {
    // E1: delta = x (-) prev; the map delta -> prev (+) delta has unit Jacobian, so this is also
    // the density in world coordinates.
    const Pose2 d = x.ominus(prev_, cos_, sin_);
    const double ex = (d.x - u_.x) / s_.x;
    const double ey = (d.y - u_.y) / s_.y;
    const double et = wrapAngle(d.theta - u_.theta) / s_.theta;
    constexpr double kLog2Pi = 1.8378770664093453;
    return -0.5 * (ex * ex + ey * ey + et * et) - log_norm_ - 1.5 * kLog2Pi;
}

}  // namespace rbpf::filter
