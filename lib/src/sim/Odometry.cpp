#include <rbpf/sim/Odometry.h>

#include <rbpf/core/Errors.h>

#include <cmath>

namespace rbpf::sim {

OdometrySimulator::OdometrySimulator(const OdometryParams& params, const Pose2& start,
                                     double true_start_heading)
    : p_(params), pose_(start), heading_offset_(wrapAngle(start.theta - true_start_heading)) {}

void OdometrySimulator::addMotion(const Pose2& piece) {
    // Recover the arc the wheels drove: heading change dtheta and arc length d along a circle
    // whose chord is (x, y). Pure translation: d = x; pure rotation: d = 0.
    const double dtheta = piece.theta;
    const double chord = std::hypot(piece.x, piece.y);
    const double sign = piece.x >= 0 ? 1.0 : -1.0;
    const double half = 0.5 * dtheta;
    const double d = sign * (std::abs(half) > 1e-12 ? chord * half / std::sin(half) : chord);
    travelled_ += std::abs(d);
    turned_ += std::abs(dtheta);
    // True wheel travel (true wheelbase), seen through the nominal radii: a wheel whose true
    // radius is (1 + e) times the nominal one travels (1 + e) times what its encoder reports.
    const double b_true = p_.wheelbase * (1.0 + p_.wheelbase_error);
    const double left = (d - 0.5 * b_true * dtheta) / (1.0 + p_.wheel_radius_error_left);
    const double right = (d + 0.5 * b_true * dtheta) / (1.0 + p_.wheel_radius_error_right);
    const double d_odo = 0.5 * (left + right);
    const double dtheta_odo = (right - left) / p_.wheelbase;
    // Back to a robot-frame increment along the odometry's own arc.
    const double h = 0.5 * dtheta_odo;
    const double chord_odo = std::abs(h) > 1e-12 ? d_odo * std::sin(h) / h : d_odo;
    Pose2 inc{chord_odo * std::cos(h), chord_odo * std::sin(h), dtheta_odo};
    if (p_.wheelbase_error == 0 && p_.wheel_radius_error_left == 0 &&
        p_.wheel_radius_error_right == 0)
        inc = piece;  // a calibrated robot reports the motion exactly (no round-off either)
    step_ = step_.oplus(inc);
}

Pose2 OdometrySimulator::endStep(double true_heading, filter::Random& rng) {
    // ALGORITHM.md E1's noise shape: sigmas linear in the step's translation and rotation.
    const double s_xy = p_.srr * travelled_ + p_.str * turned_;
    const double s_th = p_.srt * travelled_ + p_.stt * turned_;
    const double nx = rng.normal(), ny = rng.normal(), nth = rng.normal(), ng = rng.normal();
    Pose2 inc = step_;
    if (s_xy > 0 || s_th > 0)
        inc = {inc.x + s_xy * nx, inc.y + s_xy * ny, wrapAngle(inc.theta + s_th * nth)};
    pose_ = pose_.oplus(inc);
    if (p_.gyro) pose_.theta = wrapAngle(true_heading + heading_offset_ + p_.gyro_noise * ng);
    step_ = Pose2{};
    travelled_ = turned_ = 0.0;
    return pose_;
}

void validate(const OdometryParams& p) {
    const auto check = [](bool ok, const char* option, const char* what) {
        if (!ok) throw ConfigError(std::string("option --") + option + ": " + what);
    };
    check(p.wheelbase > 0 && p.wheelbase < 10, "wheelbase", "must be in (0, 10) m");
    check(std::abs(p.wheel_radius_error_left) < 0.5, "wheel-radius-error-left",
          "must be a relative error in (-0.5, 0.5)");
    check(std::abs(p.wheel_radius_error_right) < 0.5, "wheel-radius-error-right",
          "must be a relative error in (-0.5, 0.5)");
    check(std::abs(p.wheelbase_error) < 0.5, "wheelbase-error",
          "must be a relative error in (-0.5, 0.5)");
    for (const auto& [v, name] : {std::pair{p.srr, "srr"},
                                  {p.srt, "srt"},
                                  {p.str, "str"},
                                  {p.stt, "stt"},
                                  {p.gyro_noise, "gyro-noise"}})
        check(v >= 0 && v <= 10, name, "must be in [0, 10]");
}

}  // namespace rbpf::sim
