#include <rbpf/sim/Odometry.h>

#include <gtest/gtest.h>

#include <cmath>

namespace rbpf::sim {
namespace {

OdometryParams noiseless() {
    OdometryParams p;
    p.srr = p.srt = p.str = p.stt = 0.0;
    return p;
}

TEST(Odometry, WheelbaseMiscalibrationDriftsHeadingOnPureRotation) {
    // True wheelbase 2 % longer than the nominal one: the wheels travel 2 % more per radian
    // turned than the odometry assumes, so it reports 2 % more rotation.
    OdometryParams p = noiseless();
    p.wheelbase_error = 0.02;
    OdometrySimulator odo(p, {}, 0.0);
    filter::Random rng(1);
    const int steps = 100;
    double unwrapped = 0.0, previous = 0.0;
    for (int k = 0; k < steps; ++k) {
        odo.addMotion({0.0, 0.0, 2 * M_PI / steps});
        const Pose2 o = odo.endStep(0.0, rng);
        unwrapped += wrapAngle(o.theta - previous);
        previous = o.theta;
        EXPECT_NEAR(o.x, 0.0, 1e-12);
        EXPECT_NEAR(o.y, 0.0, 1e-12);
    }
    EXPECT_NEAR(unwrapped, 2 * M_PI * 1.02, 1e-9) << "one full turn reported as 1.02 turns";
    EXPECT_NEAR(wrapAngle(odo.pose().theta), 0.02 * 2 * M_PI, 1e-9) << "heading drift";
}

TEST(Odometry, WheelRadiusErrorsScaleAndCurveStraightMotion) {
    OdometryParams p = noiseless();
    p.wheel_radius_error_left = p.wheel_radius_error_right = 0.05;
    OdometrySimulator odo(p, {}, 0.0);
    filter::Random rng(1);
    odo.addMotion({1.0, 0.0, 0.0});
    const Pose2 o = odo.endStep(0.0, rng);
    EXPECT_NEAR(o.x, 1.0 / 1.05, 1e-12) << "larger true wheels: the encoders under-report";
    EXPECT_NEAR(o.theta, 0.0, 1e-12);

    OdometryParams q = noiseless();
    q.wheel_radius_error_right =
        0.01;  // the right wheel is larger: reports less, seems to turn right
    OdometrySimulator curved(q, {}, 0.0);
    curved.addMotion({1.0, 0.0, 0.0});
    const Pose2 c = curved.endStep(0.0, rng);
    const double left = 1.0, right = 1.0 / 1.01;
    EXPECT_NEAR(c.theta, (right - left) / q.wheelbase, 1e-12);
    EXPECT_LT(c.y, 0.0);
}

TEST(Odometry, CalibratedNoiselessOdometryIsExactAndNoiseScalesWithMotion) {
    OdometrySimulator exact(noiseless(), {2.0, 1.0, 0.5}, 0.5);
    filter::Random rng(9);
    exact.addMotion({0.0, 0.0, 0.25});
    exact.addMotion({0.3, 0.0, 0.0});
    const Pose2 e = exact.endStep(0.75, rng);
    const Pose2 want = Pose2{2.0, 1.0, 0.5}.oplus({0, 0, 0.25}).oplus({0.3, 0, 0});
    EXPECT_NEAR(e.x, want.x, 1e-12);
    EXPECT_NEAR(e.y, want.y, 1e-12);
    EXPECT_NEAR(e.theta, want.theta, 1e-12);

    OdometryParams p;  // default noise
    OdometrySimulator noisy(p, {}, 0.0);
    for (int k = 0; k < 10; ++k) {
        const Pose2 still = noisy.endStep(0.0, rng);  // no motion: no noise
        EXPECT_EQ(still.x, 0.0);
        EXPECT_EQ(still.theta, 0.0);
    }
    double sum2 = 0;
    const int n = 2000;
    for (int k = 0; k < n; ++k) {
        OdometrySimulator one(p, {}, 0.0);
        one.addMotion({1.0, 0.0, 0.0});
        const Pose2 o = one.endStep(0.0, rng);
        sum2 += (o.x - 1.0) * (o.x - 1.0);
    }
    EXPECT_NEAR(std::sqrt(sum2 / n), p.srr * 1.0, 0.1 * p.srr) << "x sigma = srr * 1 m";
}

TEST(Odometry, GyroReportsTheTrueHeadingInTheOdometryFrame) {
    OdometryParams p = noiseless();
    p.wheelbase_error = 0.1;  // the wheels would drift
    p.gyro = true;
    p.gyro_noise = 0.0;
    OdometrySimulator odo(p, {}, 1.0);  // odometry frame rotated by -1 rad from the world
    filter::Random rng(2);
    odo.addMotion({0.0, 0.0, 0.5});
    EXPECT_NEAR(odo.endStep(1.5, rng).theta, 0.5, 1e-12);
}

}  // namespace
}  // namespace rbpf::sim
