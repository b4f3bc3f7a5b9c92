// The SCIP 2.0 simulator against MRPT's own CHokuyoURG over loopback TCP and over a pty (a URG
// on USB): the handshake runs, scans arrive with MRPT's geometry, and every range matches the
// simulated world. Also the LidarDevice wrapper on top: scans stamped when made (also through a
// link that batches them), and a dropped connection or an unplugged tty it recovers from.
// Every wait is a condition with a timeout that fails the test.
#include <rbpf/core/Errors.h>
#include <rbpf/live/LidarDevice.h>
#include <rbpf/live/ScipProtocol.h>
#include <rbpf/live/ScipSimulator.h>
#include <rbpf/sim/Lidar.h>
#include <rbpf/sim/World.h>

#include <mrpt/core/Clock.h>
#include <mrpt/hwdrivers/CHokuyoURG.h>

#include <gtest/gtest.h>

#include "ConfigErrorOf.h"
#include "LidarReconnect.h"
#include "LidarTestRoom.h"
#include "TempDir.h"
#include "TimingSlack.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <memory>
#include <vector>

#include <unistd.h>

using namespace rbpf::live;

namespace {

using test::kSensorX;
using test::kSensorY;
rbpf::sim::World room() { return test::lidarTestRoom(); }

ScipSimulatorOptions roomOptions(const rbpf::sim::World& w) {
    ScipSimulatorOptions o;
    o.ranges = [&w](const std::vector<double>& angles, std::vector<double>& ranges) {
        for (std::size_t i = 0; i < angles.size(); ++i)
            ranges[i] = rbpf::sim::castRay(w, kSensorX, kSensorY, angles[i], 5.6);
    };
    return o;
}

}  // namespace

TEST(ScipProtocol, ChecksumsAndEncodingsMatchTheSpecExamples) {
    EXPECT_EQ(scip::checksum("00"), 'P');
    EXPECT_EQ(scip::checksum("99"), 'b');
    EXPECT_EQ(scip::checksum("DMIN:20"), '4');
    EXPECT_EQ(scip::checksum("DMAX:5600"), '_');
    EXPECT_EQ(scip::checksum("AMAX:725"), 'o');
    EXPECT_EQ(scip::encode3(5432), "1Dh");
    EXPECT_EQ(scip::encode3(1234), "0CB");
    EXPECT_EQ(scip::encode4(1000), "00?X");
    EXPECT_EQ(scip::decode("1Dh", 0, 3), 5432u);
    const std::string frame =
        scip::mdFrame("MD0044072501000", 1000, std::vector<std::uint32_t>(30, 1234));
    // echo, status, timestamp, 90 data chars in lines of 64 + 26, terminator.
    EXPECT_EQ(frame.rfind("MD0044072501000\n99b\n00?X", 0), 0u);
    EXPECT_EQ(frame.substr(frame.size() - 2), "\n\n");
    EXPECT_EQ(std::count(frame.begin(), frame.end(), '\n'), 6);
    std::string first_block;
    for (int i = 0; i < 21; ++i) first_block += "0CB";
    first_block += "0";  // 64 characters, then its sum
    EXPECT_NE(frame.find("\n" + first_block + scip::checksum(first_block) + "\n"),
              std::string::npos);
}

// The command handling the server runs per line, without a link: what MRPT's driver sends
// while opening and streaming, and commands the URG rejects.
TEST(ScipSimulator, RepliesToCommandsAsTheSensorDoes) {
    ScipSimulator sensor({});
    EXPECT_EQ(sensor.reply("BM"), scip::reply("BM", "00"));
    EXPECT_EQ(sensor.reply("BM"), scip::reply("BM", "02"));  // the laser was already on
    EXPECT_EQ(sensor.reply("MD0044072501000"), scip::reply("MD0044072501000", "00"));
    EXPECT_EQ(sensor.reply("MD0000072501000"), scip::reply("MD0000072501000", "04"));  // < AMIN
    EXPECT_EQ(sensor.reply("MD004407250100"), scip::reply("MD004407250100", "04"));    // short
    EXPECT_EQ(sensor.reply("MD0044072505000"), scip::reply("MD0044072505000", "03"));  // cluster
    EXPECT_EQ(sensor.reply("QT"), scip::reply("QT", "00"));
    EXPECT_EQ(sensor.reply("XX"), scip::reply("XX", "0E"));
    EXPECT_EQ(sensor.reply(""), scip::reply("", "0E"));
    EXPECT_EQ(sensor.stats().commands, 9u);
    EXPECT_EQ(sensor.stats().unknown, 2u);
}

TEST(ScipSimulator, MrptHokuyoDriverReadsScansMatchingTheWorld) {
    const auto world = room();
    ScipSimulator simulator(roomOptions(world));
    simulator.start();

    mrpt::hwdrivers::CHokuyoURG laser;
    laser.setMinLoggingLevel(mrpt::system::LVL_ERROR);
    laser.setIPandPort("127.0.0.1", simulator.port());
    ASSERT_TRUE(laser.turnOn());

    mrpt::obs::CObservation2DRangeScan scan;
    bool got = false, hw_error = false;
    const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(3);
    int scans = 0;
    while (scans < 3 && std::chrono::steady_clock::now() < end) {
        laser.doProcessSimple(got, scan, hw_error);
        ASSERT_FALSE(hw_error);
        if (got) ++scans;
    }
    ASSERT_EQ(scans, 3) << "scans did not arrive within 3 s";
    ASSERT_EQ(scan.getScanSize(), 682u);                      // steps 44..725
    EXPECT_NEAR(scan.aperture, 682 * 2 * M_PI / 1024, 1e-6);  // a float
    EXPECT_NEAR(scan.maxRange, 5.6, 1e-6);
    std::size_t valid = 0;
    double worst = 0.0;
    for (std::size_t i = 0; i < scan.getScanSize(); ++i) {
        const double truth =
            rbpf::sim::castRay(world, kSensorX, kSensorY, scan.getScanAngle(i), 5.6);
        if (!scan.getScanRangeValidity(i)) continue;
        ++valid;
        worst = std::max(worst, std::fabs(scan.getScanRange(i) - truth));
    }
    EXPECT_EQ(valid, 682u);
    EXPECT_LT(worst, 0.0006) << "largest range error (m)";
    // Straight ahead passes below the pillar (y 1.5..1.8): the far wall at x = 3.9, 2.4 m away.
    EXPECT_NEAR(scan.getScanRange(341), 2.4, 0.01);
    laser.turnOff();
    const auto st = simulator.stats();
    EXPECT_GE(st.frames, 3u);
    EXPECT_EQ(st.unknown, 0u);
    EXPECT_EQ(st.connections, 1u);
}

namespace {

// How far a scan's stamp is from when the nearest of the frames written last was made.
double nearestFrameError(const ScipSimulatorStats& stats, double t) {
    double best = std::numeric_limits<double>::infinity();
    for (const double made : stats.recent_frame_times) best = std::min(best, std::fabs(t - made));
    return best;
}

}  // namespace

TEST(LidarDevice, StampsScansWhenMadeAndReconnectsAfterADrop) {
    const auto world = room();
    ScipSimulator simulator(roomOptions(world));
    simulator.start();

    LidarDeviceParams p;
    p.driver = "hokuyo";
    p.port = "127.0.0.1:" + std::to_string(simulator.port());
    p.pose = {0.1, 0.0, 0.0};
    p.lost_timeout_s = 0.4;
    p.reconnect_period_s = 0.1;
    LidarDevice lidar(p);
    lidar.start();
    ASSERT_TRUE(lidar.waitUntil([](const LidarDeviceStatus& s) { return s.scans >= 5; }, 5.0))
        << lidar.status().last_error;
    EXPECT_FALSE(lidar.status().stamps_settled);  // CHokuyoURG: arrival times for 10 scans
    ASSERT_TRUE(lidar.waitUntil([](const LidarDeviceStatus& s) { return s.stamps_settled; }, 3.0));
    auto scans = lidar.takeScans();
    ASSERT_GE(scans.size(), 5u);
    const double now = mrpt::Clock::nowDouble();
    for (std::size_t i = 1; i < scans.size(); ++i) {
        EXPECT_GT(scans[i].t, scans[i - 1].t);
        EXPECT_NEAR(scans[i].t - scans[i - 1].t, 0.1, 0.05);  // 10 Hz
    }
    EXPECT_LT(now - scans.back().t, 0.5);
    // Within a few ms of the frame being made in the simulator.
    double worst = 0.0;
    for (int i = 0; i < 10; ++i) {
        const auto n = lidar.status().scans;
        ASSERT_TRUE(lidar.waitUntil([&](const LidarDeviceStatus& s) { return s.scans > n; }, 1.0));
        // Against its own frame: the simulator may have written the next one meanwhile.
        const double t = lidar.takeScans().back().t;
        worst = std::max(worst, nearestFrameError(simulator.stats(), t));
    }
    std::printf("worst stamp error against the frame's making: %.2f ms\n", 1000.0 * worst);
    // a 100 ms scan period, the sensor's 1 ms counter
    EXPECT_LT(worst, 0.005 * kTimingSlack);
    EXPECT_NEAR(scans.back().obs->sensorPose.x(), 0.1, 1e-6);

    const auto before = lidar.status();
    simulator.dropConnection();
    ASSERT_TRUE(test::reconnectsWithNewScans(lidar, before));
    EXPECT_GE(lidar.status().lost_count, 1u);
    EXPECT_GE(simulator.stats().connections, 2u);
    EXPECT_EQ(lidar.status().link, LinkStatus::Connected);
    lidar.stop();
}

// A busy network or a USB adapter hands frames over in batches (here every 230 ms, 2-3 scans):
// the scans keep the time the sensor made them, not the time they arrived. The clock offset is
// pinned by the frame that came through fastest; against 100 ms scans a 230 ms batch period
// sweeps its phase in 30 ms steps mod 100, so after 10 batches one came within 10 ms.
TEST(LidarDevice, BatchedFramesKeepTheTimeTheSensorMadeThem) {
    const auto world = room();
    auto options = roomOptions(world);
    options.batch_s = 0.23;
    ScipSimulator simulator(options);
    simulator.start();
    LidarDeviceParams p;
    p.driver = "hokuyo";
    p.port = "127.0.0.1:" + std::to_string(simulator.port());
    LidarDevice lidar(p);
    lidar.start();
    ASSERT_TRUE(lidar.waitUntil([](const LidarDeviceStatus& s) { return s.stamps_settled; }, 5.0))
        << lidar.status().last_error;
    lidar.takeScans();
    std::vector<LidarScan> all;
    double worst_newest = 0.0, worst_lag = 0.0;
    for (int batch = 0; batch < 18; ++batch) {
        const auto n = lidar.status().scans;
        ASSERT_TRUE(lidar.waitUntil([&](const LidarDeviceStatus& s) { return s.scans > n; }, 1.0));
        const double arrived = mrpt::Clock::nowDouble();
        // The rest of the batch: until 100 ms pass without a scan (batches are 230 ms apart).
        for (auto m = lidar.status().scans;
             lidar.waitUntil([&](const LidarDeviceStatus& s) { return s.scans > m; }, 0.1);)
            m = lidar.status().scans;
        auto scans = lidar.takeScans();
        ASSERT_FALSE(scans.empty());
        if (batch >= 10)
            worst_newest =
                std::max(worst_newest, nearestFrameError(simulator.stats(), scans.back().t));
        worst_lag = std::max(worst_lag, arrived - scans.front().t);
        if (batch >= 10) all.insert(all.end(), scans.begin(), scans.end());
    }
    double worst_spacing = 0.0;
    for (std::size_t i = 1; i < all.size(); ++i)
        worst_spacing = std::max(worst_spacing, std::fabs(all[i].t - all[i - 1].t - 0.1));
    std::printf(
        "batched frames: stamps %.2f ms from the making, spacing within %.2f ms of 100 ms, "
        "arrivals up to %.0f ms late\n",
        1000.0 * worst_newest, 1000.0 * worst_spacing, 1000.0 * worst_lag);
    EXPECT_GT(worst_lag, 0.15);  // arrival stamps would be this far off
    EXPECT_LT(worst_newest, 0.015);
    EXPECT_LT(worst_spacing, 0.015);
    lidar.stop();
}

TEST(LidarDevice, HokuyoOnASerialPtyMatchesTheWorldAndSurvivesAnUnplug) {
    namespace fs = std::filesystem;
    const rbpf::test::TempDir dir;
    const auto world = room();
    auto options = roomOptions(world);
    options.serial_link = dir.file("ttyACM0");
    ScipSimulator simulator(options);
    simulator.start();
    ASSERT_TRUE(fs::is_symlink(simulator.devicePath()));
    EXPECT_EQ(simulator.port(), 0u);

    LidarDeviceParams p;
    p.driver = "hokuyo";
    p.port = simulator.devicePath();
    EXPECT_NE(p.toIni().find("COM_port_LIN = " + p.port), std::string::npos);
    p.lost_timeout_s = 0.4;
    p.open_timeout_s = 1.0;
    p.reconnect_period_s = 0.1;
    LidarDevice lidar(p);
    lidar.start();
    ASSERT_TRUE(lidar.waitUntil([](const LidarDeviceStatus& s) { return s.scans >= 3; }, 4.0))
        << lidar.status().last_error;
    EXPECT_TRUE(simulator.clientConnected());
    const auto scans = lidar.takeScans();
    ASSERT_FALSE(scans.empty());
    const auto& scan = *scans.back().obs;
    ASSERT_EQ(scan.getScanSize(), 682u);
    std::size_t valid = 0;
    double worst = 0.0;
    for (std::size_t i = 0; i < scan.getScanSize(); ++i) {
        if (!scan.getScanRangeValidity(i)) continue;
        ++valid;
        const double truth =
            rbpf::sim::castRay(world, kSensorX, kSensorY, scan.getScanAngle(i), 5.6);
        worst = std::max(worst, std::fabs(scan.getScanRange(i) - truth));
    }
    EXPECT_EQ(valid, 682u);
    EXPECT_LT(worst, 0.0006) << "largest range error (m)";
    EXPECT_NEAR(scan.getScanRange(341), 2.4, 0.01);
    EXPECT_EQ(simulator.stats().unknown, 0u);  // SS115200 and the rest all understood

    // Unplug: the link vanishes, the driver's reads fail; the loss is reported.
    simulator.closeDevice();
    EXPECT_FALSE(simulator.deviceOpen());
    EXPECT_FALSE(fs::exists(fs::symlink_status(simulator.devicePath())));
    ASSERT_TRUE(lidar.waitUntil([](const LidarDeviceStatus& s) { return s.lost_count >= 1; }, 3.0))
        << lidar.status().last_error;
    const auto lost = lidar.status();
    EXPECT_NE(lost.link, LinkStatus::Connected);
    EXPECT_EQ(lost.reconnects, 0u);
    // Plug back in (a new pty behind the same path): scans resume.
    simulator.openDevice();
    ASSERT_TRUE(lidar.waitUntil(
        [&](const LidarDeviceStatus& s) { return s.reconnects >= 1 && s.scans >= lost.scans + 3; },
        5.0))
        << "lost " << lidar.status().lost_count << ", reconnects " << lidar.status().reconnects
        << ", scans " << lidar.status().scans << ": " << lidar.status().last_error;
    EXPECT_EQ(lidar.status().link, LinkStatus::Connected);
    EXPECT_EQ(simulator.stats().opens, 2u);
    EXPECT_GE(simulator.stats().connections, 2u);
    lidar.stop();
    simulator.stop();
    EXPECT_FALSE(fs::exists(fs::symlink_status(options.serial_link)));
}

// The baud rate and a host:port's TCP port are whole numbers in range, not the start of a
// number cast to int.
TEST(LidarDeviceParams, BaudAndTcpPortAreWholeNumbersInRange) {
    const auto errorOf = [](const std::string& text) {
        return rbpf::test::configErrorOf<LidarDeviceParams>(text, "lidar");
    };
    EXPECT_NE(errorOf("driver: sick-serial\nport: /dev/ttyUSB0\nbaud: 9600.5\n")
                  .find("lidar.baud: '9600.5' is not an integer"),
              std::string::npos);
    EXPECT_NE(errorOf("driver: sick-serial\nport: /dev/ttyUSB0\nbaud: 1e12\n")
                  .find("lidar.baud: '1e12' is not an integer"),
              std::string::npos);
    for (const char* port : {"10.0.0.5:70000", "10.0.0.5:10940x", "10.0.0.5:-1", "10.0.0.5:"})
        EXPECT_NE(errorOf(std::string("driver: hokuyo\nport: \"") + port + "\"\n")
                      .find("lidar.port: '" + std::string(port) + "' has no valid TCP port"),
                  std::string::npos)
            << port;
    EXPECT_EQ(errorOf("driver: sick-serial\nport: /dev/ttyUSB0\nbaud: 500000\n"), "");
    EXPECT_EQ(errorOf("driver: hokuyo\nport: 10.0.0.5:65535\n"), "");
}

TEST(LidarDeviceParams, BadKeysAndValuesNameTheKey) {
    const auto yaml = [](const std::string& text) {
        return mrpt::containers::yaml::FromText(text);
    };
    try {
        LidarDeviceParams::fromYaml(yaml("driver: hokuyo\nbogus: 1\n"));
        FAIL() << "no error";
    } catch (const rbpf::ConfigError& e) {
        EXPECT_NE(std::string(e.what()).find("lidar.bogus"), std::string::npos) << e.what();
    }
    try {
        LidarDeviceParams::fromYaml(yaml("driver: velodyne\n"));
        FAIL() << "no error";
    } catch (const rbpf::ConfigError& e) {
        EXPECT_NE(std::string(e.what()).find("lidar.driver"), std::string::npos) << e.what();
    }
    // The mrpt section is a mapping, also when written as a scalar.
    EXPECT_EQ(rbpf::test::configErrorOf<LidarDeviceParams>(
                  "driver: hokuyo\nport: 10.0.0.5:10940\nmrpt: 5\n", "lidar"),
              "lidar.mrpt: must be a mapping of ini keys");
    // CSickLaserSerial's FOV sets the scans' aperture: only the two the LMS2xx has.
    for (const char* fov : {"wide", "90"}) {
        try {
            LidarDeviceParams::fromYaml(yaml(std::string("driver: sick-serial\nport: /dev/ttyUSB0\n"
                                                         "mrpt:\n  FOV: ") +
                                             fov + "\n"));
            FAIL() << "no error for FOV " << fov;
        } catch (const rbpf::ConfigError& e) {
            EXPECT_NE(std::string(e.what()).find("lidar.mrpt.FOV"), std::string::npos) << e.what();
            EXPECT_NE(std::string(e.what()).find(fov), std::string::npos) << e.what();
        }
    }
    EXPECT_NO_THROW(LidarDeviceParams::fromYaml(
        yaml("driver: sick-serial\nport: /dev/ttyUSB0\nmrpt:\n  FOV: 100\n")));
    const auto p = LidarDeviceParams::fromYaml(yaml(
        "driver: hokuyo\nport: 10.0.0.5:10940\npose_yaw_deg: 90\nmrpt:\n  reduced_fov: 180\n"));
    const std::string ini = p.toIni();
    EXPECT_NE(ini.find("IP_DIR = 10.0.0.5"), std::string::npos) << ini;
    EXPECT_NE(ini.find("PORT_DIR = 10940"), std::string::npos) << ini;
    EXPECT_NE(ini.find("pose_yaw = 90"), std::string::npos) << ini;
    EXPECT_NE(ini.find("reduced_fov = 180"), std::string::npos) << ini;
    EXPECT_EQ(
        LidarDeviceParams::fromYaml(yaml("driver: rplidar\nport: /dev/ttyUSB0\n")).mrptClass(),
        "CRoboPeakLidar");
}
