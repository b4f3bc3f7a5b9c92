// Base Control mapping, the simulated base's kinematics and encoder odometry with wrap-around,
// without any I/O.
#include <rbpf/live/EncoderOdometry.h>
#include <rbpf/live/KobukiKinematics.h>
#include <rbpf/live/SimulatedBase.h>

#include <gtest/gtest.h>

#include <cmath>

using namespace rbpf::live::kobuki;
using rbpf::Pose2;

namespace {
constexpr double kPi = 3.14159265358979323846;

// Steps the base at 50 Hz, feeding every reading to the odometry, for `seconds`.
void drive(SimulatedBase& base, EncoderOdometry& odo, std::uint16_t& ts, double seconds) {
    const int steps = int(std::lround(seconds / 0.02));
    for (int k = 0; k < steps; ++k) {
        base.step(0.02);
        ts = std::uint16_t(ts + 20);
        odo.update(base.leftEncoder(), base.rightEncoder(), ts);
    }
}
}  // namespace

TEST(KobukiKinematics, MappingRoundTripsThroughBaseControl) {
    struct Case {
        double v, w;
    };
    for (const Case c : {Case{0.3, 0.0}, Case{-0.2, 0.0}, Case{0.0, 1.5}, Case{0.0, -0.7},
                         Case{0.25, 0.5}, Case{0.25, -0.5}, Case{-0.1, 0.8}, Case{0.5, 2.0}}) {
        const BaseControl bc = baseControlFromVelocity(c.v, c.w);
        const BodyVelocity back = velocityFromBaseControl(bc);
        // Integer mm fields: allow the rounding they imply.
        EXPECT_NEAR(back.v, c.v, 0.004) << c.v << " " << c.w;
        EXPECT_NEAR(back.w, c.w, 0.02) << c.v << " " << c.w;
        EXPECT_NEAR(back.v_right - back.v_left, back.w * kWheelbase, 1e-9);
    }
    // General case: the speed field is the outer wheel's speed.
    const BaseControl left_turn = baseControlFromVelocity(0.2, 1.0);
    EXPECT_EQ(left_turn.radius_mm, 200);
    EXPECT_EQ(left_turn.speed_mm_s, 315);  // (200 + 115) * 1
    // Saturation at the int16 range.
    EXPECT_EQ(baseControlFromVelocity(100.0, 0.0).speed_mm_s, 32767);
}

TEST(KobukiKinematics, WrapDeltaHandlesBothDirections) {
    EXPECT_EQ(wrapDelta16(5, 65530), 11);
    EXPECT_EQ(wrapDelta16(65530, 5), -11);
    EXPECT_EQ(wrapDelta16(1000, 1000), 0);
}

TEST(EncoderOdometry, FirstReadingOnlySeeds) {
    EncoderOdometry odo;
    const Pose2 inc = odo.update(40000, 123, 500);
    EXPECT_EQ(inc.x, 0.0);
    EXPECT_EQ(odo.pose().x, 0.0);
    odo.update(40000 + 11724, 123 + 11724, 520);
    EXPECT_NEAR(odo.pose().x, 11724 / kTicksPerMetre, 1e-12);
    EXPECT_NEAR(odo.v(), 1.0 / 0.02, 0.01);
}

TEST(EncoderOdometry, ResumeContinuesWithinTheLimitAndSeedsBeyondIt) {
    EncoderOdometry odo;
    odo.update(1000, 1000, 0);
    odo.update(1000 + 1172, 1000 + 1172, 20);  // 0.1 m straight
    ASSERT_NEAR(odo.pose().x, 0.1, 1e-3);

    // The link was down while both wheels ran 0.5 m: within a 0.6 m limit, the travel counts.
    odo.resume(0.6);
    const Pose2 inc = odo.update(1000 + 1172 + 5862, 1000 + 1172 + 5862, 520);
    EXPECT_TRUE(odo.lastUpdateResumed());
    EXPECT_NEAR(inc.x, 0.5, 1e-3);
    EXPECT_NEAR(odo.pose().x, 0.6, 1e-3);
    odo.update(1000 + 1172 + 5862 + 117, 1000 + 1172 + 5862 + 117, 540);
    EXPECT_FALSE(odo.lastUpdateResumed());  // only the first reading after resume()
    EXPECT_NEAR(odo.v(), 0.5, 0.01);        // 1 cm in 20 ms

    // After a power cycle the counters restart near 0: a jump over the limit seeds instead.
    const Pose2 before = odo.pose();
    odo.resume(0.6);
    const Pose2 seeded = odo.update(3, 7, 10);
    EXPECT_EQ(seeded.x, 0.0);
    EXPECT_EQ(seeded.theta, 0.0);
    EXPECT_FALSE(odo.lastUpdateResumed());
    EXPECT_EQ(odo.pose().x, before.x);
    EXPECT_EQ(odo.pose().theta, before.theta);
    odo.update(3 + 1172, 7 + 1172, 30);  // and from there it counts again
    EXPECT_NEAR(odo.pose().x - before.x, 0.1, 1e-3);
}

TEST(EncoderOdometry, FollowsTheSimulatedBaseAcrossEncoderWrap) {
    SimulatedBase base;
    base.setEncoders(65000, 65000);
    EncoderOdometry odo;
    std::uint16_t ts = 65500;  // the firmware clock wraps as well
    odo.update(base.leftEncoder(), base.rightEncoder(), ts);

    base.setCommand(baseControlFromVelocity(0.2, 0.0));
    drive(base, odo, ts, 2.0);
    EXPECT_LT(base.leftEncoder(), 10000);  // wrapped forward past 65535
    EXPECT_NEAR(base.pose().x, 0.4, 1e-9);
    EXPECT_NEAR(odo.pose().x, 0.4, 2e-4);
    EXPECT_NEAR(odo.v(), 0.2, 0.01);

    base.setCommand(baseControlFromVelocity(0.0, -1.0));  // clockwise: right wheel backward
    drive(base, odo, ts, 1.5);
    EXPECT_NEAR(base.pose().theta, -1.5, 1e-6);
    EXPECT_NEAR(odo.pose().theta, base.pose().theta, 0.002);
    EXPECT_NEAR(odo.w(), -1.0, 0.02);

    base.setCommand(baseControlFromVelocity(-0.2, 0.0));
    drive(base, odo, ts, 2.0);
    EXPECT_GT(base.rightEncoder(), 60000);  // wrapped backward below 0
    EXPECT_NEAR(odo.pose().x, base.pose().x, 1e-3);
    EXPECT_NEAR(odo.pose().y, base.pose().y, 1e-3);
    EXPECT_NEAR(odo.pose().theta, base.pose().theta, 0.002);
    EXPECT_NEAR(base.pose().y, 0.4 * std::sin(1.5), 1e-6);
}

TEST(SimulatedBase, ArcMatchesClosedForm) {
    SimulatedBase base;
    base.setCommand({315, 200});  // v 0.2 m/s on a 0.2 m radius to the left: w = 1 rad/s
    for (int k = 0; k < 50; ++k) base.step(0.02);
    // After 1 s on a circle of radius 0.2 m centred at (0, 0.2).
    EXPECT_NEAR(base.pose().x, 0.2 * std::sin(1.0), 1e-9);
    EXPECT_NEAR(base.pose().y, 0.2 * (1 - std::cos(1.0)), 1e-9);
    EXPECT_NEAR(base.pose().theta, 1.0, 1e-9);
    EXPECT_NEAR(base.rightTravel() - base.leftTravel(), kWheelbase * 1.0, 1e-9);
    EXPECT_EQ(base.gyroAngleCdeg(), std::int16_t(std::lround(100 * 180 / kPi)));
    EXPECT_EQ(base.gyroRateCdeg(), std::int16_t(std::lround(100 * 180 / kPi)));
}

TEST(SimulatedBase, GyroAngleWrapsToHalfOpenRange) {
    SimulatedBase base;
    base.setPose({0, 0, kPi});
    EXPECT_EQ(base.gyroAngleCdeg(), -18000);
    base.setPose({0, 0, -kPi / 2});
    EXPECT_EQ(base.gyroAngleCdeg(), -9000);
}
