// LiveSession against the simulated robot (pty Kobuki + loopback SCIP lidar, the hardware
// path): teleoperation within its limits, the dead-man stop, the user taking over from the
// tour, the recorded Steps, and a device that never answers.
#include <rbpf/core/Errors.h>
#include <rbpf/live/LiveSession.h>
#include <rbpf/live/SimulatedRobot.h>

#include <gtest/gtest.h>

#include "Eventually.h"
#include "TempDir.h"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <functional>
#include <thread>

#include <unistd.h>

using namespace rbpf::live;

namespace {

using rbpf::test::eventually;

using rbpf::test::TempDir;

LiveConfig simulatedConfig() {
    LiveConfig c;
    c.simulated = true;
    c.teleop.max_linear = 0.25;
    c.teleop.max_angular = 0.8;
    c.teleop.deadman_s = 0.3;
    return c;
}

double travelled(const rbpf::Pose2& a, const rbpf::Pose2& b) {
    return std::hypot(a.x - b.x, a.y - b.y);
}

}  // namespace

TEST(LiveSession, TeleopIsClampedToTheLimitsAndTheDeadManStopsTheBase) {
    TempDir dir;
    const auto session = LiveSession::start(simulatedConfig(), dir.file("live.rawlog"));
    SimulatedKobuki& kobuki = session->simulator()->kobuki();

    session->teleop(5.0, 0.0);  // far over the limit
    ASSERT_TRUE(eventually([&] { return kobuki.lastCommand().speed_mm_s != 0; }, 2.0));
    EXPECT_EQ(kobuki.lastCommand().speed_mm_s, 250);  // mm/s: max_linear
    EXPECT_EQ(kobuki.lastCommand().radius_mm, 0);

    // Nobody renews the command: within deadman_s (+ a few 20 ms packets) the base stops.
    const auto released = std::chrono::steady_clock::now();
    ASSERT_TRUE(eventually([&] { return kobuki.lastCommand() == kobuki::BaseControl{}; }, 2.0));
    const double stop_after =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - released).count();
    EXPECT_LT(stop_after, 0.3 + 0.2);
    const rbpf::Pose2 stopped = kobuki.truePose();
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    EXPECT_LT(travelled(kobuki.truePose(), stopped), 0.005);  // and stays stopped

    session->teleop(0.0, -3.0);  // turning on the spot, clamped to max_angular
    ASSERT_TRUE(eventually([&] { return kobuki.lastCommand().speed_mm_s != 0; }, 2.0));
    EXPECT_EQ(kobuki.lastCommand().radius_mm, 1);  // spin in place (HARDWARE.md 1.4)
    EXPECT_NEAR(std::abs(kobuki.lastCommand().speed_mm_s), 0.8 * 230.0 / 2.0, 1.0);  // w b / 2
    session->stopBase();
    EXPECT_TRUE(eventually([&] { return kobuki.lastCommand() == kobuki::BaseControl{}; }, 1.0));
}

TEST(LiveSession, RenewedTeleopKeepsDrivingAndTakesOverFromTheTour) {
    TempDir dir;
    const auto session = LiveSession::start(simulatedConfig(), dir.file("live.rawlog"));
    SimulatedKobuki& kobuki = session->simulator()->kobuki();
    auto source = session->stepSource();
    session->startTour();
    ASSERT_TRUE(eventually([&] { return kobuki.lastCommand().speed_mm_s != 0; }, 3.0));

    // Held key: renewed every 100 ms (the GUI's rate) for 1 s, forward at 0.2 m/s.
    const rbpf::Pose2 start = kobuki.truePose();
    for (int i = 0; i < 10; ++i) {
        session->teleop(0.2, 0.0);
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
        EXPECT_EQ(kobuki.lastCommand().speed_mm_s, 200) << "at " << i;
        EXPECT_EQ(kobuki.lastCommand().radius_mm, 0) << "at " << i;
    }
    EXPECT_NEAR(travelled(kobuki.truePose(), start), 0.2, 0.05);
    // Released: the tour does not come back; the base stops.
    ASSERT_TRUE(eventually([&] { return kobuki.lastCommand() == kobuki::BaseControl{}; }, 1.0));
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    EXPECT_TRUE(kobuki.lastCommand() == kobuki::BaseControl{});
    EXPECT_FALSE(session->tourFinished());

    // Every scan received became a recorded Step, delivered once the session is stopped.
    session->requestStop();
    std::size_t steps = 0;
    while (source->next()) ++steps;
    const auto stats = session->sourceStats();
    EXPECT_GT(steps, 5u);
    EXPECT_EQ(stats.steps_recorded, steps);
    EXPECT_EQ(stats.steps_delivered, steps);
    EXPECT_GT(std::filesystem::file_size(dir.file("live.rawlog")), 1000u);
}

TEST(LiveSession, SilentDevicesNameThemselvesAndCancelReturnsQuickly) {
    TempDir dir;
    LiveConfig c;
    c.connect_timeout_s = 0.4;
    c.kobuki.port = "/nonexistent/kobuki";
    c.lidar.port = "/nonexistent/ttyACM0";
    try {
        LiveSession::start(c, dir.file("live.rawlog"));
        FAIL() << "no device, but the session started";
    } catch (const rbpf::IoError& e) {
        EXPECT_NE(std::string(e.what()).find("kobuki: cannot open /nonexistent/kobuki"),
                  std::string::npos)
            << e.what();
    }
    c.connect_timeout_s = 30.0;
    const auto t0 = std::chrono::steady_clock::now();
    try {
        LiveSession::start(c, dir.file("live.rawlog"), [] { return true; });
        FAIL() << "cancelled, but the session started";
    } catch (const rbpf::IoError& e) {
        EXPECT_NE(std::string(e.what()).find("cancelled"), std::string::npos) << e.what();
    }
    EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 5.0);
}
