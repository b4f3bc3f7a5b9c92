// The driver against the simulated Kobuki over a real pseudo-terminal: handshake, odometry on a
// commanded path, encoder wrap, faults mid-stream, safety stop, and the device vanishing.
// Every wait is an explicit condition with a timeout that fails the test.
#include <rbpf/core/Errors.h>
#include <rbpf/live/EncoderOdometry.h>
#include <rbpf/live/KobukiDriver.h>
#include <rbpf/live/KobukiKinematics.h>
#include <rbpf/live/SimulatedKobuki.h>

#include <gtest/gtest.h>

#include "Eventually.h"
#include "KobukiTestLink.h"
#include "TempDir.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <optional>
#include <thread>
#include <vector>

#include <unistd.h>

using namespace rbpf::live;
using rbpf::Pose2;

namespace {

constexpr double kPi = 3.14159265358979323846;

using rbpf::test::eventually;

using test::connected;
using test::paramsFor;

// Waits until two packets the driver decoded, with different base timestamps, carry the same
// encoder ticks. Call it once the sim has obeyed a stop: the base stood still between the two,
// so every packet the driver reads from then on, including any still queued in the pty, says
// so too. (Counting packets instead fails when the driver lags behind a loaded machine.)
bool standstillSeen(const KobukiDriver& driver, double timeout_s = 2.0) {
    std::optional<OdometrySample> first;
    return eventually(
        [&] {
            const auto s = driver.latest();
            if (!s) return false;
            if (!first || s->left_ticks != first->left_ticks ||
                s->right_ticks != first->right_ticks) {
                first = s;
                return false;
            }
            return s->firmware_ms != first->firmware_ms;
        },
        timeout_s);
}

// Stops the base and waits until the driver has read it standing, so driver odometry and
// ground truth describe the same, now stationary, robot.
void stopAndSettle(KobukiDriver& driver, SimulatedKobuki& sim) {
    driver.stopMotion();
    ASSERT_TRUE(eventually([&] { return sim.lastCommand() == kobuki::BaseControl{}; }, 2.0));
    ASSERT_TRUE(standstillSeen(driver));
}

// The base reports whole encoder ticks and whole milliseconds, so one packet's speed is off by
// up to a tick and a millisecond over its interval (about 7 % at 50 Hz); over the whole run
// those errors no longer add up. Checks both on the samples taken at full speed.
void expectSpeedWithinQuantisation(const std::vector<OdometrySample>& samples, double v) {
    constexpr double kTick = 1.0 / kobuki::kTicksPerMetre;
    const OdometrySample* first = nullptr;
    const OdometrySample* prev = nullptr;
    int checked = 0;
    for (const OdometrySample& s : samples) {
        if (s.encoder_pose.x < 0.05) continue;  // still starting off
        if (!first) first = &s;
        if (prev) {
            const int dt_ms = kobuki::wrapDelta16(s.firmware_ms, prev->firmware_ms);
            ASSERT_GT(dt_ms, 1);
            const double bound = (v * 1e-3 + kTick) / ((dt_ms - 1) * 1e-3);
            EXPECT_NEAR(s.v, v, bound) << "over " << dt_ms << " ms";
            ++checked;
        }
        prev = &s;
    }
    ASSERT_GT(checked, 20);
    const int span_ms = kobuki::wrapDelta16(prev->firmware_ms, first->firmware_ms);
    const double mean = (prev->encoder_pose.x - first->encoder_pose.x) / (span_ms * 1e-3);
    EXPECT_NEAR(mean, v, (v * 1e-3 + kTick) / ((span_ms - 1) * 1e-3))
        << "over " << span_ms << " ms";
}

void expectPoseNear(const Pose2& actual, const Pose2& expected, double tol_xy, double tol_theta) {
    EXPECT_NEAR(actual.x, expected.x, tol_xy);
    EXPECT_NEAR(actual.y, expected.y, tol_xy);
    EXPECT_NEAR(rbpf::wrapAngle(actual.theta - expected.theta), 0.0, tol_theta);
}

using rbpf::test::TempDir;

}  // namespace

TEST(KobukiDriver, HandshakeReadsVersionsAndUdid) {
    SimulatedKobukiOptions opt;
    opt.udid = {0x11223344, 0x55667788, 0x99AABBCC};
    SimulatedKobuki sim(opt);
    sim.start();
    EXPECT_EQ(sim.devicePath().rfind("/dev/pts/", 0), 0u) << sim.devicePath();
    KobukiDriver driver(paramsFor(sim));
    EXPECT_EQ(driver.status().link, LinkStatus::Stopped);
    driver.start();
    ASSERT_TRUE(connected(driver)) << driver.status().last_error;
    ASSERT_TRUE(
        driver.waitUntil([](const KobukiDriverStatus& s) { return s.gains.has_value(); }, 2.0));
    const KobukiDriverStatus st = driver.status();
    ASSERT_TRUE(st.version);
    EXPECT_EQ(st.version->firmware.text(), "1.2.0");
    EXPECT_EQ(st.version->hardware.text(), "1.0.4");
    EXPECT_EQ(st.version->udid, opt.udid);
    EXPECT_TRUE(st.version->firmware_supported);
    EXPECT_TRUE(st.version->firmware_recommended);
    EXPECT_EQ(st.gains->p, 100000u);
    EXPECT_NEAR(st.battery.voltage, 16.5, 1e-9);
    EXPECT_EQ(st.battery.level, BatteryLevel::Healthy);
    EXPECT_NEAR(st.battery.percent, 100.0, 1e-9);
    EXPECT_EQ(st.bad_checksums, 0u);
    // The driver stops asking once answered: requests stop growing.
    const auto asked = sim.stats().request_extras;
    const auto seen = st.packets;
    ASSERT_TRUE(
        driver.waitUntil([&](const KobukiDriverStatus& s) { return s.packets >= seen + 5; }, 2.0));
    EXPECT_LE(sim.stats().request_extras, asked + 1);
    EXPECT_GT(sim.stats().base_controls, 0u);
    EXPECT_EQ(sim.stats().bad_checksums_received, 0u);
}

TEST(KobukiDriver, IncompatibleFirmwareRefusesMotion) {
    SimulatedKobukiOptions opt;
    opt.firmware = {2, 0, 0};
    SimulatedKobuki sim(opt);
    sim.start();
    KobukiDriver driver(paramsFor(sim));
    driver.start();
    ASSERT_TRUE(driver.waitUntil(
        [](const KobukiDriverStatus& s) { return s.link == LinkStatus::Incompatible; }, 3.0));
    driver.setVelocity(0.2, 0.0);
    const auto seen = driver.status().packets;
    ASSERT_TRUE(
        driver.waitUntil([&](const KobukiDriverStatus& s) { return s.packets >= seen + 5; }, 2.0));
    EXPECT_EQ(sim.lastCommand(), kobuki::BaseControl{});
    EXPECT_GT(driver.status().safety.refused_commands, 0u);
}

TEST(KobukiDriver, OdometryFollowsStraightThenRotationInPlace) {
    SimulatedKobuki sim;
    sim.start();
    KobukiDriver driver(paramsFor(sim));
    driver.start();
    ASSERT_TRUE(connected(driver));
    driver.takeSamples();

    // 0.2 m/s straight for about 2 s (until the true base has covered 0.4 m).
    driver.setVelocity(0.2, 0.0);
    ASSERT_TRUE(eventually([&] { return sim.truePose().x >= 0.4; }, 4.0));
    const auto straight = driver.takeSamples();
    expectSpeedWithinQuantisation(straight, 0.2);
    const double x_at_stop = sim.truePose().x;
    stopAndSettle(driver, sim);
    const Pose2 truth1 = sim.truePose();
    EXPECT_GE(truth1.x, 0.4);
    // The stop took effect within ~10 packets of the call (measured from the call, so a test
    // thread that the scheduler held after seeing 0.4 m does not count against the driver).
    EXPECT_LT(truth1.x - x_at_stop, 0.05);
    const OdometrySample s1 = *driver.latest();
    // Tolerance: encoder quantisation (1 tick = 0.085 mm) plus gyro quantisation (0.01 deg).
    expectPoseNear(s1.pose, truth1, 0.002, 0.002);
    expectPoseNear(s1.encoder_pose, truth1, 0.002, 0.002);
    EXPECT_TRUE(s1.has_gyro);

    // Rotation in place, 1 rad/s counter-clockwise, to about 90 degrees.
    driver.setVelocity(0.0, 1.0);
    ASSERT_TRUE(eventually([&] { return sim.lastCommand() == kobuki::BaseControl{115, 1}; }, 2.0));
    ASSERT_TRUE(eventually([&] { return sim.truePose().theta >= kPi / 2; }, 4.0));
    stopAndSettle(driver, sim);
    const Pose2 truth2 = sim.truePose();
    EXPECT_LT(truth2.theta, kPi / 2 + 0.3);
    EXPECT_NEAR(truth2.x, truth1.x, 1e-9);  // in place
    const OdometrySample s2 = *driver.latest();
    expectPoseNear(s2.pose, truth2, 0.002, 0.002);
    expectPoseNear(s2.encoder_pose, truth2, 0.002, 0.003);

    // The samples are time-ordered and the MRPT form carries the same pose.
    const auto samples = driver.takeSamples();
    ASSERT_GT(straight.size() + samples.size(), 100u);
    for (std::size_t k = 1; k < samples.size(); ++k) ASSERT_GE(samples[k].t, samples[k - 1].t);
    const auto obs = toObservation(samples.back());
    EXPECT_NEAR(obs->odometry.phi(), samples.back().pose.theta, 1e-12);
    EXPECT_EQ(obs->encoderLeftTicks, samples.back().left_ticks);
}

// The simulator's ground truth is where the base is now. A command must not rewrite the
// motion it already reported: a stop read at a tick applies from that tick on.
TEST(KobukiDriver, TruePoseNeverGoesBackWhenTheBaseStops) {
    SimulatedKobuki sim;
    sim.start();
    KobukiDriver driver(paramsFor(sim));
    driver.start();
    ASSERT_TRUE(connected(driver));
    double worst_step_back = 0.0;
    for (int stop = 0; stop < 4; ++stop) {
        driver.setVelocity(0.2, 0.0);
        const double from = sim.truePose().x;
        ASSERT_TRUE(eventually([&] { return sim.truePose().x >= from + 0.02; }, 2.0));
        driver.stopMotion();
        // Poll the truth as fast as we can until the stop has taken effect and a few ticks on.
        double last = sim.truePose().x;
        const auto ticks = sim.stats().ticks;
        const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(2);
        bool stopped = false;
        while ((!stopped || sim.stats().ticks < ticks + 5) &&
               std::chrono::steady_clock::now() < deadline) {
            const double x = sim.truePose().x;
            worst_step_back = std::max(worst_step_back, last - x);
            last = x;
            if (!stopped && sim.lastCommand() == kobuki::BaseControl{}) stopped = true;
        }
        ASSERT_TRUE(stopped) << "the stop never reached the base";
    }
    EXPECT_EQ(worst_step_back, 0.0);
}

// A USB adapter or a busy host hands the packets over in batches: the samples keep the time
// the base made them (its ms counter), so odometry between them is still its speed.
TEST(KobukiDriver, BatchedPacketsKeepTheTimeTheBaseMadeThem) {
    SimulatedKobukiOptions opt;
    opt.batch_s = 0.1;                 // five 20 ms packets at a time
    opt.initial_timestamp_ms = 65000;  // and the counter wraps on the way
    SimulatedKobuki sim(opt);
    sim.start();
    KobukiDriver driver(paramsFor(sim));
    driver.start();
    ASSERT_TRUE(connected(driver));
    driver.setVelocity(0.2, 0.0);
    ASSERT_TRUE(eventually([&] { return sim.truePose().x >= 0.1; }, 4.0));  // up to speed
    driver.takeSamples();
    ASSERT_TRUE(eventually([&] { return sim.truePose().x >= 0.5; }, 4.0));
    const auto samples = driver.takeSamples();
    driver.stopMotion();
    ASSERT_GT(samples.size(), 50u);
    // Stamped on arrival, five samples would share one time and the next come 100 ms on: the
    // spacing would be off by up to 100 ms and the speed between most samples unbounded.
    double worst_dt = 0.0, worst_speed = 0.0;
    std::size_t off_speed = 0;
    for (std::size_t k = 1; k < samples.size(); ++k) {
        const double dt = samples[k].t - samples[k - 1].t;
        const auto counter_ms =
            static_cast<std::uint16_t>(samples[k].firmware_ms - samples[k - 1].firmware_ms);
        worst_dt = std::max(worst_dt, std::fabs(dt - counter_ms / 1000.0));
        const double ds = samples[k].pose.x - samples[k - 1].pose.x;
        const double speed_error = dt > 0 ? std::fabs(ds / dt - 0.2) : 1e9;
        worst_speed = std::max(worst_speed, speed_error);
        if (speed_error > 0.02) {  // beyond the counter's 1 ms steps in ~20 ms
            ++off_speed;
            std::printf("samples %zu-%zu: dt %.4f s, counter %u ms, ds %.5f m\n", k - 1, k, dt,
                        unsigned(counter_ms), ds);
        }
    }
    std::printf(
        "batched samples: worst spacing error %.2f ms, worst speed error %.4f m/s, "
        "%zu of %zu pairs over 0.02 m/s\n",
        1000.0 * worst_dt, worst_speed, off_speed, samples.size() - 1);
    EXPECT_LT(worst_dt, 0.002);
    // Seen once under a loaded ctest: one pair off with correct stamps (not reproduced since).
    EXPECT_LE(off_speed, samples.size() / 50);
}

TEST(KobukiDriver, EncoderWrapAroundNear65535) {
    SimulatedKobukiOptions opt;
    opt.initial_left_ticks = 65300;
    opt.initial_right_ticks = 65500;
    opt.initial_timestamp_ms = 65400;
    SimulatedKobuki sim(opt);
    sim.start();
    KobukiDriverParams p = paramsFor(sim);
    p.use_gyro_heading = false;  // odometry from the encoders alone
    KobukiDriver driver(p);
    driver.start();
    ASSERT_TRUE(connected(driver));
    driver.setVelocity(0.2, 0.0);
    ASSERT_TRUE(eventually([&] { return sim.truePose().x >= 0.1; }, 3.0));  // 1172 ticks
    stopAndSettle(driver, sim);
    const OdometrySample s = *driver.latest();
    EXPECT_LT(s.left_ticks, 2000);  // the counters did wrap
    EXPECT_LT(s.right_ticks, 2000);
    EXPECT_FALSE(s.has_gyro);
    expectPoseNear(s.pose, sim.truePose(), 0.001, 0.002);
}

TEST(KobukiDriver, GarbageAndBadChecksumsMidStream) {
    SimulatedKobuki sim;
    sim.start();
    KobukiDriver driver(paramsFor(sim));
    driver.start();
    ASSERT_TRUE(connected(driver));
    driver.setVelocity(0.2, 0.0);
    ASSERT_TRUE(eventually([&] { return sim.truePose().x >= 0.05; }, 3.0));

    kobuki::Bytes noise;  // no 0xAA, so none of it can start a frame
    for (int k = 0; k < 300; ++k) noise.push_back(std::uint8_t((k * 37 + 11) % 0xAA));
    sim.injectGarbage(noise);
    sim.corruptNextPackets(5);
    ASSERT_TRUE(eventually([&] { return sim.truePose().x >= 0.15; }, 3.0));
    sim.injectGarbage({0xAA, 0x55, 0x01});              // impossible LENGTH
    sim.injectGarbage({0xAA, 0x55, 0x05, 0x01, 0x02});  // truncated frame eating the next header
    ASSERT_TRUE(eventually([&] { return sim.truePose().x >= 0.25; }, 3.0));
    stopAndSettle(driver, sim);

    const KobukiDriverStatus st = driver.status();
    EXPECT_EQ(st.link, LinkStatus::Connected);
    EXPECT_EQ(st.bad_checksums, 6u);
    EXPECT_EQ(st.malformed, 1u);
    EXPECT_GE(st.discarded_bytes, noise.size());
    EXPECT_EQ(st.lost_count, 0u);
    expectPoseNear(driver.latest()->pose, sim.truePose(), 0.002, 0.002);
}

TEST(KobukiDriver, SafetyStopOnBumperAndWheelDrop) {
    SimulatedKobuki sim;
    sim.setBatteryVoltage(13.9);
    sim.start();
    KobukiDriver driver(paramsFor(sim));
    driver.start();
    ASSERT_TRUE(connected(driver));
    EXPECT_EQ(driver.status().battery.level, BatteryLevel::Low);

    sim.setBumper(0x02);
    ASSERT_TRUE(driver.waitUntil(
        [](const KobukiDriverStatus& s) { return s.safety.forward_blocked; }, 2.0));
    driver.setVelocity(0.2, 0.0);
    const auto seen = driver.status().packets;
    ASSERT_TRUE(
        driver.waitUntil([&](const KobukiDriverStatus& s) { return s.packets >= seen + 5; }, 2.0));
    EXPECT_EQ(sim.lastCommand(), kobuki::BaseControl{});
    EXPECT_GT(driver.status().safety.refused_commands, 0u);
    // Backing away and turning are still allowed.
    driver.setVelocity(-0.1, 0.0);
    ASSERT_TRUE(eventually([&] { return sim.lastCommand() == kobuki::BaseControl{-100, 0}; }, 2.0));
    driver.setVelocity(0.0, 1.0);
    ASSERT_TRUE(eventually([&] { return sim.lastCommand() == kobuki::BaseControl{115, 1}; }, 2.0));

    sim.setBumper(0);
    sim.setWheelDrop(0x01);  // wheel drop: nothing moves
    ASSERT_TRUE(eventually([&] { return sim.lastCommand() == kobuki::BaseControl{}; }, 2.0));
    EXPECT_TRUE(driver.status().safety.motion_blocked);
    EXPECT_FALSE(driver.status().safety.forward_blocked);
    sim.setWheelDrop(0);
    ASSERT_TRUE(eventually([&] { return sim.lastCommand() == kobuki::BaseControl{115, 1}; }, 2.0));
}

TEST(KobukiDriver, DeviceVanishesAndComesBack) {
    TempDir dir;
    SimulatedKobukiOptions opt;
    opt.link_path = dir.path() + "/kobuki";  // like udev's /dev/kobuki symlink
    SimulatedKobuki sim(opt);
    sim.start();
    ASSERT_TRUE(std::filesystem::is_symlink(opt.link_path));
    KobukiDriver driver(paramsFor(sim));
    driver.start();
    ASSERT_TRUE(connected(driver));
    driver.setVelocity(0.2, 0.0);
    ASSERT_TRUE(eventually([&] { return sim.truePose().x >= 0.05; }, 3.0));
    stopAndSettle(driver, sim);
    const Pose2 before = driver.latest()->pose;
    const auto asked = sim.stats().request_extras;

    sim.closeDevice();  // unplugged: hang-up on the slave, link removed
    ASSERT_TRUE(
        driver.waitUntil([](const KobukiDriverStatus& s) { return s.lost_count == 1; }, 2.0));
    ASSERT_TRUE(driver.waitUntil(
        [](const KobukiDriverStatus& s) { return s.link == LinkStatus::Reconnecting; }, 2.0));
    EXPECT_FALSE(driver.status().last_error.empty());

    sim.openDevice();  // plugged back in: a new pty behind the same link
    ASSERT_TRUE(driver.waitUntil(
        [](const KobukiDriverStatus& s) {
            return s.link == LinkStatus::Connected && s.reconnects == 1;
        },
        3.0))
        << toString(driver.status().link) << ": " << driver.status().last_error;
    EXPECT_GT(sim.stats().request_extras, asked);  // the handshake ran again
    // The pose carries on without a jump, and motion works again.
    const auto seen = driver.status().packets;
    ASSERT_TRUE(
        driver.waitUntil([&](const KobukiDriverStatus& s) { return s.packets >= seen + 2; }, 2.0));
    expectPoseNear(driver.latest()->pose, before, 1e-9, 1e-9);
    driver.setVelocity(0.2, 0.0);
    ASSERT_TRUE(eventually([&] { return sim.truePose().x >= 0.1; }, 3.0));
    stopAndSettle(driver, sim);
    expectPoseNear(driver.latest()->pose, sim.truePose(), 0.002, 0.002);
}

// Unplugged while driving: the base runs on under its last command and counts; the driver
// takes that travel into the pose when the link comes back (before: re-seeded, 0.44 m lost).
TEST(KobukiDriver, TravelDuringAnOutageIsKept) {
    TempDir dir;
    SimulatedKobukiOptions opt;
    opt.link_path = dir.path() + "/kobuki";
    SimulatedKobuki sim(opt);
    sim.start();
    KobukiDriverParams p = paramsFor(sim);
    p.use_gyro_heading = true;
    KobukiDriver driver(p);
    driver.start();
    ASSERT_TRUE(connected(driver));
    driver.setVelocity(0.2, 0.3);
    ASSERT_TRUE(eventually([&] { return sim.truePose().x >= 0.05; }, 3.0));
    sim.closeDevice();
    ASSERT_TRUE(
        driver.waitUntil([](const KobukiDriverStatus& s) { return s.lost_count == 1; }, 2.0));
    const double x_at_loss = sim.truePose().x;
    ASSERT_TRUE(eventually([&] { return sim.truePose().x >= x_at_loss + 0.15; }, 3.0));
    sim.openDevice();
    ASSERT_TRUE(driver.waitUntil(
        [](const KobukiDriverStatus& s) {
            return s.link == LinkStatus::Connected && s.reconnects == 1;
        },
        3.0))
        << driver.status().last_error;
    stopAndSettle(driver, sim);
    // One increment spans the outage (an arc taken as a chord), so allow a little in x/y; the
    // gyro keeps the heading exact.
    expectPoseNear(driver.latest()->pose, sim.truePose(), 0.01, 0.002);
}

// Power-cycled while away: the counters restart elsewhere; the pose goes on without a jump.
TEST(KobukiDriver, EncoderResetDuringAnOutageDoesNotJump) {
    TempDir dir;
    SimulatedKobukiOptions opt;
    opt.link_path = dir.path() + "/kobuki";
    SimulatedKobuki sim(opt);
    sim.start();
    KobukiDriver driver(paramsFor(sim));
    driver.start();
    ASSERT_TRUE(connected(driver));
    driver.setVelocity(0.2, 0.0);
    ASSERT_TRUE(eventually([&] { return sim.truePose().x >= 0.05; }, 3.0));
    stopAndSettle(driver, sim);
    const Pose2 before = driver.latest()->pose;
    sim.closeDevice();
    ASSERT_TRUE(
        driver.waitUntil([](const KobukiDriverStatus& s) { return s.lost_count == 1; }, 2.0));
    sim.withBase([](kobuki::SimulatedBase& b) { b.setEncoders(30000, 50000); });
    sim.openDevice();
    ASSERT_TRUE(driver.waitUntil(
        [](const KobukiDriverStatus& s) {
            return s.link == LinkStatus::Connected && s.reconnects == 1;
        },
        3.0));
    const auto seen = driver.status().packets;
    ASSERT_TRUE(
        driver.waitUntil([&](const KobukiDriverStatus& s) { return s.packets >= seen + 3; }, 2.0));
    expectPoseNear(driver.latest()->pose, before, 1e-9, 1e-9);
}

TEST(KobukiDriver, SilentDeviceTimesOutAndRecovers) {
    SimulatedKobuki sim;
    sim.start();
    KobukiDriverParams p = paramsFor(sim);
    p.lost_timeout_s = 0.3;
    KobukiDriver driver(p);
    driver.start();
    ASSERT_TRUE(connected(driver));
    sim.stop();  // the pty stays open but nothing is streamed
    ASSERT_TRUE(
        driver.waitUntil([](const KobukiDriverStatus& s) { return s.lost_count == 1; }, 2.0));
    EXPECT_NE(driver.status().last_error.find("no valid packet"), std::string::npos)
        << driver.status().last_error;
    sim.start();
    ASSERT_TRUE(driver.waitUntil(
        [](const KobukiDriverStatus& s) {
            return s.link == LinkStatus::Connected && s.reconnects == 1;
        },
        3.0))
        << driver.status().last_error;
}

TEST(KobukiDriver, CommandTimeoutStopsAndResetZeroesThePose) {
    SimulatedKobuki sim;
    sim.start();
    KobukiDriverParams p = paramsFor(sim);
    p.command_timeout_s = 0.2;
    KobukiDriver driver(p);
    driver.start();
    ASSERT_TRUE(connected(driver));
    driver.setVelocity(0.2, 0.0);
    ASSERT_TRUE(eventually([&] { return sim.lastCommand() == kobuki::BaseControl{200, 0}; }, 2.0));
    // Nobody renews the command: the driver itself sends the stop.
    ASSERT_TRUE(eventually([&] { return sim.lastCommand() == kobuki::BaseControl{}; }, 2.0));
    EXPECT_GT(sim.truePose().x, 0.01);  // it did drive for most of the 0.2 s first
    // Packets from before the stop may still be queued; a reset followed by one of them would
    // add its motion to the zeroed pose.
    ASSERT_TRUE(standstillSeen(driver));

    driver.resetOdometry();
    const auto seen = driver.status().packets;
    ASSERT_TRUE(
        driver.waitUntil([&](const KobukiDriverStatus& s) { return s.packets >= seen + 2; }, 2.0));
    expectPoseNear(driver.latest()->pose, Pose2{}, 1e-3, 1e-3);
}

TEST(KobukiDriver, MissingPortKeepsTryingWithoutThrowing) {
    TempDir dir;
    KobukiDriverParams p;
    p.port = dir.path() + "/nothing-here";
    KobukiDriver driver(p);
    driver.start();
    ASSERT_TRUE(
        driver.waitUntil([](const KobukiDriverStatus& s) { return !s.last_error.empty(); }, 2.0));
    EXPECT_EQ(driver.status().link, LinkStatus::Connecting);
    EXPECT_NE(driver.status().last_error.find("nothing-here"), std::string::npos);
    driver.stop();
    EXPECT_EQ(driver.status().link, LinkStatus::Stopped);
}

TEST(KobukiDriver, BadParamsNameTheKey) {
    KobukiDriverParams p;
    p.lost_timeout_s = 0;
    try {
        KobukiDriver driver(p);
        FAIL() << "expected ConfigError";
    } catch (const rbpf::ConfigError& e) {
        EXPECT_NE(std::string(e.what()).find("kobuki.lost_timeout_s"), std::string::npos);
    }
}
