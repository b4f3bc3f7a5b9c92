// The live source on the real device path against the simulated robot: KobukiDriver on the
// SimulatedKobuki pty, LidarDevice (MRPT's CHokuyoURG) on the SCIP simulator. Steps come out
// with odometry interpolated to each scan's time and are recorded as they arrive; after both
// cables are pulled mid-session, every step received is recorded and replays from the rawlog.
// Every wait is a condition with a timeout that fails the test.
#include <rbpf/io/Source.h>
#include <rbpf/live/KobukiDriver.h>
#include <rbpf/live/LidarDevice.h>
#include <rbpf/live/LiveSource.h>
#include <rbpf/live/SimulatedRobot.h>

#include <gtest/gtest.h>

#include "TempDir.h"

#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

#include <unistd.h>

using namespace rbpf::live;

namespace {

using rbpf::test::TempDir;

// The robot, its two device drivers, connected; the caller adds the source.
struct Rig {
    SimulatedRobot robot;
    std::unique_ptr<KobukiDriver> base;
    std::unique_ptr<LidarDevice> lidar;

    explicit Rig(const std::string& link) : robot(params(link)) {
        robot.start();
        KobukiDriverParams kp;
        kp.port = robot.kobukiPort();
        kp.lost_timeout_s = 0.3;
        base = std::make_unique<KobukiDriver>(kp);
        LidarDeviceParams lp;
        lp.port = robot.lidarAddress();
        lp.pose = robot.params().lidar_mount;
        lp.lost_timeout_s = 0.4;
        lp.reconnect_period_s = 0.1;
        lidar = std::make_unique<LidarDevice>(lp);
        base->start();
        lidar->start();
    }
    static SimulatedRobotParams params(const std::string& link) {
        SimulatedRobotParams p;
        p.kobuki_link = link;
        return p;
    }
    bool connected() {
        return base->waitUntil(
                   [](const KobukiDriverStatus& s) { return s.link == LinkStatus::Connected; },
                   3.0) &&
               lidar->waitUntil([](const LidarDeviceStatus& s) { return s.scans > 0; }, 5.0);
    }
};

// Pulls Steps until `n` have arrived; after `timeout_s` the source is stopped (so the caller's
// count check fails instead of hanging).
std::vector<rbpf::io::Step> collect(LiveSource& source, std::size_t n, double timeout_s) {
    std::vector<rbpf::io::Step> out;
    std::mutex m;
    std::condition_variable cv;
    bool finished = false;
    std::thread guard([&] {
        std::unique_lock<std::mutex> lock(m);
        if (!cv.wait_for(lock, std::chrono::duration<double>(timeout_s), [&] { return finished; }))
            source.requestStop();
    });
    while (out.size() < n) {
        auto s = source.next();
        if (!s) break;
        out.push_back(std::move(*s));
    }
    {
        std::lock_guard<std::mutex> lock(m);
        finished = true;
    }
    cv.notify_all();
    guard.join();
    return out;
}

}  // namespace

TEST(LiveSource, StepsCarryOdometryInterpolatedToTheScanTime) {
    TempDir dir;
    Rig rig(dir.file("kobuki"));
    ASSERT_TRUE(rig.connected()) << rig.lidar->status().last_error;
    // A constant arc: odometry is then a known function of time.
    const double v = 0.2, w = 0.3;
    rig.base->setVelocity(v, w);
    std::this_thread::sleep_for(std::chrono::milliseconds(300));  // up to speed
    rig.lidar->takeScans();

    LiveSourceOptions o;
    o.rawlog_path = dir.file("live.rawlog");
    LiveSource source(*rig.base, *rig.lidar, o);
    EXPECT_LT(source.progress(), 0.0);
    source.start();
    const auto steps = collect(source, 1000, 2.5);  // 2.5 s of scans, then stopped
    rig.base->stopMotion();

    ASSERT_GE(steps.size(), 20u);
    double worst_speed = 0.0, worst_rate = 0.0;
    for (std::size_t i = 0; i < steps.size(); ++i) {
        EXPECT_EQ(steps[i].index, i);
        EXPECT_TRUE(steps[i].has_odometry);
        EXPECT_EQ(steps[i].scan.size(), 682u);
        if (i == 0) continue;
        const double dt = steps[i].timestamp - steps[i - 1].timestamp;
        ASSERT_GT(dt, 0.05);
        const auto d = steps[i].odometry.ominus(steps[i - 1].odometry);
        const double arc = std::hypot(d.x, d.y);
        worst_speed = std::max(worst_speed, std::fabs(arc / dt - v) / v);
        worst_rate = std::max(worst_rate, std::fabs(d.theta / dt - w) / w);
    }
    // "Last odometry seen" would be off by up to a 20 ms packet (20 % of a 100 ms step).
    std::printf("worst relative error between scans: speed %.4f, turn rate %.4f\n", worst_speed,
                worst_rate);
    EXPECT_LT(worst_speed, 0.08) << "worst relative speed error between scans";
    EXPECT_LT(worst_rate, 0.08) << "worst relative turn-rate error between scans";

    const auto st = source.stats();
    EXPECT_EQ(st.steps_recorded, steps.size());
    EXPECT_EQ(st.scans_received, steps.size());
    EXPECT_GT(st.odometry_samples, 4 * steps.size());
    auto replay = rbpf::io::openSource(o.rawlog_path);
    std::size_t n = 0;
    while (auto s = replay->next()) {
        ASSERT_LT(n, steps.size());
        EXPECT_NEAR(s->odometry.x, steps[n].odometry.x, 1e-9);
        EXPECT_NEAR(s->odometry.theta, steps[n].odometry.theta, 1e-9);
        EXPECT_NEAR(s->timestamp, steps[n].timestamp, 1e-6);
        ++n;
    }
    EXPECT_EQ(n, steps.size());
}

TEST(LiveSource, PulledCablesLoseNoReceivedStep) {
    TempDir dir;
    Rig rig(dir.file("kobuki"));
    ASSERT_TRUE(rig.connected()) << rig.lidar->status().last_error;
    rig.base->setVelocity(0.1, 0.2);
    LiveSourceOptions o;
    o.rawlog_path = dir.file("live.rawlog");
    LiveSource source(*rig.base, *rig.lidar, o);
    source.start();
    auto steps = collect(source, 8, 3.0);
    ASSERT_EQ(steps.size(), 8u);

    rig.robot.lidar().dropConnection();
    rig.robot.kobuki().closeDevice();
    ASSERT_TRUE(
        rig.base->waitUntil([](const KobukiDriverStatus& s) { return s.lost_count >= 1; }, 3.0));
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    rig.robot.kobuki().openDevice();
    ASSERT_TRUE(
        rig.lidar->waitUntil([](const LidarDeviceStatus& s) { return s.reconnects >= 1; }, 6.0))
        << rig.lidar->status().last_error;
    ASSERT_TRUE(
        rig.base->waitUntil([](const KobukiDriverStatus& s) { return s.reconnects >= 1; }, 6.0))
        << rig.base->status().last_error;
    const auto more = collect(source, 10, 3.0);
    ASSERT_EQ(more.size(), 10u);
    steps.insert(steps.end(), more.begin(), more.end());
    source.requestStop();
    for (auto s = source.next(); s; s = source.next()) steps.push_back(std::move(*s));

    const auto st = source.stats();
    EXPECT_EQ(st.scans_received, st.steps_produced);
    EXPECT_EQ(st.steps_produced, st.steps_recorded);
    EXPECT_EQ(st.steps_delivered, st.steps_recorded);
    EXPECT_EQ(steps.size(), st.steps_recorded);
    EXPECT_GE(rig.lidar->status().lost_count, 1u);
    std::size_t replayed = 0;
    auto replay = rbpf::io::openSource(o.rawlog_path);
    while (replay->next()) ++replayed;
    EXPECT_EQ(replayed, st.steps_recorded);
    std::printf("disconnect: scans received %llu, steps recorded %llu, replayed %zu\n",
                static_cast<unsigned long long>(st.scans_received),
                static_cast<unsigned long long>(st.steps_recorded), replayed);
}
