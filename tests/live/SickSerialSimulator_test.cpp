// The LMS2xx simulator on a pty against MRPT's own CSickLaserSerial, directly and through
// LidarDevice (driver sick-serial): the start-up telegram sequence runs, scans arrive with the
// simulated ranges at the beam angles of the configured FOV/resolution (cm and mm modes), the
// pty vanishing is reported and recovered, and corrupted scans and garbage never become scans.
// Also the LMS2xx framing, CRC and scan codec on bad input. Every wait is a condition with a
// timeout that fails the test.
#include <rbpf/core/Errors.h>
#include <rbpf/live/LidarDevice.h>
#include <rbpf/live/Lms2xxProtocol.h>
#include <rbpf/live/SickSerialSimulator.h>
#include <rbpf/sim/Lidar.h>
#include <rbpf/sim/World.h>

#include <mrpt/hwdrivers/CSickLaserSerial.h>
#include <mrpt/system/crc.h>

#include <gtest/gtest.h>

#include "LidarReconnect.h"
#include "LidarTestRoom.h"
#include "TempDir.h"

#include <fcntl.h>
#include <poll.h>
#include <termios.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <memory>
#include <random>
#include <string>
#include <vector>

using namespace rbpf::live;
namespace fs = std::filesystem;

namespace {

using rbpf::test::TempDir;
using test::kSensorX;
using test::kSensorY;
rbpf::sim::World room() { return test::lidarTestRoom(); }
constexpr double kHoleFrom = 0.5, kHoleTo = 0.7;  // rad: beams here return nothing

bool noReturn(double a) { return a > kHoleFrom && a < kHoleTo; }

SickSerialSimulatorOptions roomOptions(const rbpf::sim::World& w, const std::string& link = {}) {
    SickSerialSimulatorOptions o;
    o.link_path = link;
    o.period_s = 0.04;
    o.ranges = [&w](const std::vector<double>& angles, std::vector<double>& ranges) {
        for (std::size_t i = 0; i < angles.size(); ++i)
            ranges[i] = noReturn(angles[i])
                            ? 0.0
                            : rbpf::sim::castRay(w, kSensorX, kSensorY, angles[i], 20.0);
    };
    return o;
}

// Checks `scan` against the room for an LMS2xx set to fov/res. `check_angles`: the scan's own
// geometry is right (LidarDevice); MRPT's raw scan always claims 180 deg, so only its ranges
// are compared, beam by beam, at the sensor's true angles.
void expectRoomScan(const rbpf::sim::World& world, const mrpt::obs::CObservation2DRangeScan& scan,
                    int fov, int res, bool mm, bool check_angles) {
    const auto angles = SickSerialSimulator::beamAngles(fov, res);
    ASSERT_EQ(scan.getScanSize(), angles.size());
    EXPECT_TRUE(scan.rightToLeft);
    EXPECT_NEAR(scan.maxRange, mm ? 32.7 : 81.0, 1e-3);
    const double tol = (mm ? 0.0005 : 0.005) + 1e-5;  // half the unit of the encoding
    double worst = 0.0, worst_angle = 0.0;
    std::size_t holes = 0;
    for (std::size_t i = 0; i < scan.getScanSize(); ++i) {
        const double a = angles[i];
        if (check_angles) worst_angle = std::max(worst_angle, std::fabs(scan.getScanAngle(i) - a));
        if (noReturn(a)) {
            ++holes;
            EXPECT_FALSE(scan.getScanRangeValidity(i)) << "beam " << i;
            continue;
        }
        ASSERT_TRUE(scan.getScanRangeValidity(i)) << "beam " << i;
        const double truth = rbpf::sim::castRay(world, kSensorX, kSensorY, a, 20.0);
        worst = std::max(worst, std::fabs(scan.getScanRange(i) - truth));
    }
    EXPECT_LT(worst, tol) << "largest range error (m)";
    if (check_angles) {
        EXPECT_NEAR(scan.aperture, fov * M_PI / 180.0, 1e-6);
        EXPECT_LT(worst_angle, 1e-5) << "largest angle error (rad)";
    }
    const double step = res * M_PI / 18000.0;
    EXPECT_NEAR(static_cast<double>(holes), (kHoleTo - kHoleFrom) / step, 1.01);
    // The middle beam looks straight ahead, below the pillar: the far wall x = 3.9, 2.4 m away.
    EXPECT_NEAR(scan.getScanRange(angles.size() / 2), 2.4, 0.01);
}

// The host side of the pty, raw: sends telegrams, collects ACK/NAK bytes and reply frames.
class RawHost {
   public:
    explicit RawHost(const std::string& path) {
        fd_ = ::open(path.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK);
        termios tio{};
        if (fd_ >= 0 && ::tcgetattr(fd_, &tio) == 0) {
            ::cfmakeraw(&tio);
            ::tcsetattr(fd_, TCSANOW, &tio);
        }
    }
    ~RawHost() {
        if (fd_ >= 0) ::close(fd_);
    }
    bool ok() const { return fd_ >= 0; }
    void send(const lms2xx::Bytes& b) {
        ASSERT_EQ(::write(fd_, b.data(), b.size()), static_cast<ssize_t>(b.size()));
    }
    void command(const lms2xx::Bytes& payload) {
        send(lms2xx::frame(lms2xx::kHostAddress, payload));
    }
    // Reads until `acks` ACK/NAK bytes and `frames` frames arrived (2 s at most). ACK/NAK
    // bytes only count between frames.
    void collect(std::size_t acks, std::size_t frames) {
        const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(2);
        while ((acks_.size() < acks || frames_.size() < frames) &&
               std::chrono::steady_clock::now() < end) {
            pollfd p{fd_, POLLIN, 0};
            if (::poll(&p, 1, 20) <= 0) continue;
            std::uint8_t buf[1024];
            const ssize_t n = ::read(fd_, buf, sizeof buf);
            for (ssize_t i = 0; i < n; ++i) {
                if (pending_.empty() && (buf[i] == lms2xx::kAck || buf[i] == lms2xx::kNak)) {
                    acks_.push_back(buf[i]);
                    continue;
                }
                pending_.push_back(buf[i]);
                splitter_.feed(&buf[i], 1);
                if (auto f = splitter_.next()) {
                    frames_.push_back(*f);
                    pending_.clear();
                }
            }
        }
    }
    std::vector<std::uint8_t> acks_;
    std::vector<lms2xx::Frame> frames_;

   private:
    int fd_ = -1;
    lms2xx::FrameSplitter splitter_;
    lms2xx::Bytes pending_;
};

LidarDeviceParams sickParams(const std::string& port, int fov, int res, bool mm) {
    LidarDeviceParams p;
    p.driver = "sick-serial";
    p.port = port;
    p.baud = 38400;
    p.mrpt["FOV"] = std::to_string(fov);
    p.mrpt["resolution"] = std::to_string(res);
    p.mrpt["mm_mode"] = mm ? "1" : "0";
    p.lost_timeout_s = 0.3;
    p.open_timeout_s = 2.0;
    p.reconnect_period_s = 0.1;
    return p;
}

}  // namespace

TEST(Lms2xxProtocol, CrcMatchesMrptAndFramesRoundTrip) {
    std::mt19937 rng(7);
    for (int len : {1, 2, 5, 37, 732}) {
        std::vector<std::uint8_t> d(static_cast<std::size_t>(len));
        for (auto& b : d) b = static_cast<std::uint8_t>(rng());
        EXPECT_EQ(lms2xx::crc16(d.data(), d.size()),
                  mrpt::system::compute_CRC16(d.data(), d.size(), 0x8005))
            << "len " << len;
    }
    // MRPT's status query, byte for byte: 02 00 01 00 31, then the CRC little-endian.
    const auto q = lms2xx::frame(lms2xx::kHostAddress, {0x31});
    ASSERT_EQ(q.size(), 7u);
    EXPECT_EQ(lms2xx::Bytes(q.begin(), q.begin() + 5),
              (lms2xx::Bytes{0x02, 0x00, 0x01, 0x00, 0x31}));
    const std::uint16_t crc = mrpt::system::compute_CRC16(q.data(), 5, 0x8005);
    EXPECT_EQ(q[5], crc & 0xFF);
    EXPECT_EQ(q[6], crc >> 8);

    // Garbage, a good frame, a frame with a bad CRC, an absurd length, then a split frame.
    lms2xx::FrameSplitter s(64);
    lms2xx::Bytes stream = {0x11, 0x22, 0x33};
    const auto a = lms2xx::frame(0x80, {0xA0, 0x00, 0x10});
    auto bad = lms2xx::frame(0x80, {0xB1, 0x01, 0x02});
    bad.back() ^= 0x40;
    stream.insert(stream.end(), a.begin(), a.end());
    stream.insert(stream.end(), bad.begin(), bad.end());
    for (std::uint8_t b : {0x02, 0x80, 0xFF, 0x7F}) stream.push_back(b);
    const auto c = lms2xx::frame(0x80, {0xBB, 0x01, 180, 0, 50, 0, 0x10});
    stream.insert(stream.end(), c.begin(), c.begin() + 6);
    s.feed(stream.data(), stream.size());
    auto f = s.next();
    ASSERT_TRUE(f);
    EXPECT_EQ(f->address, 0x80);
    EXPECT_EQ(f->payload, (lms2xx::Bytes{0xA0, 0x00, 0x10}));
    EXPECT_FALSE(s.next());  // the rest is bad or incomplete
    EXPECT_EQ(s.badCrc(), 1u);
    s.feed(c.data() + 6, c.size() - 6);
    f = s.next();
    ASSERT_TRUE(f);
    EXPECT_EQ(f->payload[0], 0xBB);
    EXPECT_FALSE(s.next());
    EXPECT_GE(s.garbage(), 3u + 4u);
}

TEST(Lms2xxProtocol, ScanPayloadEncodesModesAndRejectsBadLengths) {
    lms2xx::ScanData s;
    s.ranges = {lms2xx::encodeRange(1.234, false), lms2xx::encodeRange(0.0, false),
                lms2xx::encodeRange(95.0, false), lms2xx::encodeRange(NAN, false)};
    EXPECT_EQ(s.ranges[0], 123u);
    EXPECT_EQ(s.ranges[1], 0x1FFFu);
    EXPECT_EQ(s.ranges[2], 0x1FFFu);
    EXPECT_EQ(s.ranges[3], 0x1FFFu);
    EXPECT_EQ(lms2xx::encodeRange(1.2344, true), 1234u);
    EXPECT_EQ(lms2xx::encodeRange(40.0, true), 0x7FFFu);
    const auto p = lms2xx::scanPayload(s);
    ASSERT_EQ(p.size(), 4u + 8u);
    EXPECT_EQ(p[0], 0xB0);
    EXPECT_EQ(p[1], 4u);
    EXPECT_EQ(p[2], 0u);  // cm mode
    const auto back = lms2xx::parseScanPayload(p);
    ASSERT_TRUE(back);
    EXPECT_EQ(back->ranges, s.ranges);
    EXPECT_FALSE(back->mm_mode);
    s.mm_mode = true;
    const auto pm = lms2xx::scanPayload(s);
    EXPECT_EQ(pm[2], 0x40);
    EXPECT_TRUE(lms2xx::parseScanPayload(pm)->mm_mode);
    for (std::size_t cut = 0; cut < p.size(); ++cut)
        EXPECT_FALSE(lms2xx::parseScanPayload(lms2xx::Bytes(p.begin(), p.begin() + cut))) << cut;
    auto other = p;
    other[0] = 0xB1;
    EXPECT_FALSE(lms2xx::parseScanPayload(other));
    // 361 beams (180 deg at 0.5) fit CSickLaserSerial's 800-byte frame; 401 (100 at 0.25) not.
    EXPECT_LE(6u + 4u + 2u * 361u, lms2xx::kMrptMaxFrameBytes);
    EXPECT_GT(6u + 4u + 2u * 401u, lms2xx::kMrptMaxFrameBytes);
}

TEST(SickSerialSimulator, AnswersTelegramsAcksAndNaks) {
    SickSerialSimulatorOptions bad_mode;
    bad_mode.res_cdeg = 25;  // 0.25 deg needs the 100 deg FOV
    EXPECT_THROW(SickSerialSimulator{bad_mode}, rbpf::ConfigError);
    SickSerialSimulator sim;
    sim.start();
    RawHost h(sim.devicePath());
    ASSERT_TRUE(h.ok());
    h.command({0x31});
    h.collect(1, 1);
    ASSERT_EQ(h.acks_.size(), 1u);
    EXPECT_EQ(h.acks_[0], lms2xx::kAck);
    ASSERT_EQ(h.frames_.size(), 1u);
    EXPECT_EQ(h.frames_[0].address, lms2xx::kSensorAddress);
    EXPECT_EQ(h.frames_[0].payload[0], 0xB1);
    // Configuration needs the password; a wrong one is refused.
    const lms2xx::Bytes wrong = {0x20, 0x00, 'S', 'I', 'C', 'K', '_', 'L', 'M', 'X'};
    h.command(wrong);
    h.command({0x74});
    h.collect(3, 3);
    ASSERT_EQ(h.frames_.size(), 3u);
    EXPECT_EQ(h.frames_[1].payload, (lms2xx::Bytes{0xA0, 0x01, 0x10}));
    ASSERT_EQ(h.frames_[2].payload.size(), 0x23u);
    lms2xx::Bytes cfg = h.frames_[2].payload;
    cfg[0] = 0x77;
    cfg[6] = 0x06;
    cfg[7] = 0x01;  // mm
    h.command(cfg);
    h.collect(4, 4);
    ASSERT_EQ(h.frames_.size(), 4u);
    EXPECT_EQ(h.frames_[3].payload[1], 0x00) << "configured without the password";
    EXPECT_FALSE(sim.stats().mm_mode);
    h.command({0x20, 0x00, 'S', 'I', 'C', 'K', '_', 'L', 'M', 'S'});
    h.command(cfg);
    h.command({0x20, 0x25});
    h.command({0x3B, 100, 0, 25, 0});  // 0.25 deg over 100 deg: 401 beams
    h.command({0x3B, 180, 0, 25, 0});  // not an LMS2xx mode: refused, the last one kept
    h.collect(9, 9);
    ASSERT_EQ(h.frames_.size(), 9u);
    EXPECT_EQ(h.frames_[4].payload, (lms2xx::Bytes{0xA0, 0x00, 0x10}));
    EXPECT_EQ(h.frames_[5].payload[0], 0xF7);
    EXPECT_EQ(h.frames_[5].payload[1], 0x01);
    EXPECT_EQ(h.frames_[7].payload, (lms2xx::Bytes{0xBB, 0x01, 100, 0, 25, 0, 0x10}));
    EXPECT_EQ(h.frames_[8].payload, (lms2xx::Bytes{0xBB, 0x00, 100, 0, 25, 0, 0x10}));
    auto st = sim.stats();
    EXPECT_TRUE(st.mm_mode);
    EXPECT_FALSE(st.installation_mode);
    EXPECT_EQ(st.fov_deg, 100);
    EXPECT_EQ(st.res_cdeg, 25);
    // A bad CRC, an unknown command and line noise: NAK, NAK, skipped.
    auto bad = lms2xx::frame(lms2xx::kHostAddress, {0x31});
    bad.back() ^= 1;
    h.send({0x55, 0xAA});
    h.send(bad);
    h.command({0x99});
    h.collect(11, 9);
    ASSERT_EQ(h.acks_.size(), 11u);
    EXPECT_EQ(h.acks_[9], lms2xx::kNak);
    EXPECT_EQ(h.acks_[10], lms2xx::kNak);
    st = sim.stats();
    EXPECT_EQ(st.bad_crc_received, 1u);
    EXPECT_EQ(st.naks, 2u);
    EXPECT_GE(st.garbage_bytes, 2u);
    // Continuous mode streams 0xB0 scans: 401 beams in mm.
    h.command({0x20, 0x24});
    h.collect(12, 13);
    ASSERT_EQ(h.frames_.size(), 13u);
    EXPECT_EQ(h.frames_[9].payload[0], 0xA0);
    for (std::size_t i = 10; i < 13; ++i) {
        const auto scan = lms2xx::parseScanPayload(h.frames_[i].payload);
        ASSERT_TRUE(scan) << i;
        EXPECT_TRUE(scan->mm_mode);
        EXPECT_EQ(scan->ranges, std::vector<std::uint16_t>(401, 1000));
    }
    EXPECT_TRUE(sim.stats().continuous);
}

TEST(SickSerialSimulator, MrptDriverReadsCmAndMmScansMatchingTheWorld) {
    const auto world = room();
    struct Case {
        int fov, res;
        bool mm;
    };
    for (const Case c : {Case{180, 50, false}, Case{180, 100, true}, Case{100, 50, true}}) {
        SCOPED_TRACE("FOV " + std::to_string(c.fov) + " res " + std::to_string(c.res) +
                     (c.mm ? " mm" : " cm"));
        SickSerialSimulator sim(roomOptions(world));
        sim.start();
        mrpt::hwdrivers::CSickLaserSerial laser;
        laser.setMinLoggingLevel(mrpt::system::LVL_ERROR);
        laser.setSerialPort(sim.devicePath());
        laser.setBaudRate(38400);
        laser.setScanFOV(c.fov);
        laser.setScanResolution(c.res);
        laser.setMillimeterMode(c.mm);
        const auto t0 = std::chrono::steady_clock::now();
        ASSERT_NO_THROW(laser.initialize());
        const double startup =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        EXPECT_LT(startup, 2.0);
        auto st = sim.stats();
        EXPECT_TRUE(st.continuous);
        EXPECT_EQ(st.mm_mode, c.mm);
        EXPECT_EQ(st.fov_deg, c.fov);
        EXPECT_EQ(st.res_cdeg, c.res);
        EXPECT_EQ(st.naks, 0u);
        EXPECT_EQ(st.baud, 9600) << "the pty answered at the first rate: no baud switch";

        mrpt::obs::CObservation2DRangeScan scan;
        bool got = false, hw_error = false;
        int scans = 0;
        const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(3);
        while (scans < 3 && std::chrono::steady_clock::now() < end) {
            laser.doProcessSimple(got, scan, hw_error);
            ASSERT_FALSE(hw_error);
            if (got) ++scans;
        }
        ASSERT_EQ(scans, 3) << "scans did not arrive within 3 s";
        // MRPT 2.5.8 claims 180 deg whatever the FOV (LidarDevice corrects it, next test).
        EXPECT_NEAR(scan.aperture, M_PI, 1e-6);
        expectRoomScan(world, scan, c.fov, c.res, c.mm, /*check_angles=*/c.fov == 180);
    }
}

TEST(SickSerialSimulator, MrptDropsFramesLongerThan800Bytes) {
    // 100 deg at 0.25 deg is a real LMS2xx mode, but its 812-byte frames exceed
    // CSickLaserSerial's buffer check: it starts, and never returns a scan.
    SickSerialSimulator sim;
    sim.start();
    mrpt::hwdrivers::CSickLaserSerial laser;
    laser.setMinLoggingLevel(mrpt::system::LVL_ERROR);
    laser.setSerialPort(sim.devicePath());
    laser.setScanFOV(100);
    laser.setScanResolution(25);
    ASSERT_NO_THROW(laser.initialize());
    EXPECT_EQ(sim.stats().res_cdeg, 25);
    mrpt::obs::CObservation2DRangeScan scan;
    bool got = false, hw_error = false;
    int scans = 0;
    const auto end = std::chrono::steady_clock::now() + std::chrono::milliseconds(600);
    while (std::chrono::steady_clock::now() < end) {
        laser.doProcessSimple(got, scan, hw_error);
        if (got) ++scans;
    }
    EXPECT_GE(sim.stats().scans, 5u);
    EXPECT_EQ(scans, 0);
}

TEST(SickSerialSimulator, LidarDeviceReportsAVanishedPtyAndReconnects) {
    const auto world = room();
    TempDir dir;
    SickSerialSimulator sim(roomOptions(world, dir.file("sick")));
    sim.start();
    LidarDevice lidar(sickParams(sim.devicePath(), 100, 50, false));
    lidar.start();
    ASSERT_TRUE(lidar.waitUntil([](const LidarDeviceStatus& s) { return s.scans >= 5; }, 5.0))
        << lidar.status().last_error;
    auto scans = lidar.takeScans();
    ASSERT_GE(scans.size(), 5u);
    expectRoomScan(world, *scans.back().obs, 100, 50, false, /*check_angles=*/true);
    EXPECT_EQ(lidar.status().link, LinkStatus::Connected);

    const auto before = lidar.status();
    EXPECT_EQ(before.lost_count, 0u);
    sim.closeDevice();  // unplugged: hang-up on the slave, link removed
    ASSERT_TRUE(lidar.waitUntil(
        [](const LidarDeviceStatus& s) {
            return s.lost_count >= 1 && s.link != LinkStatus::Connected;
        },
        3.0))
        << "link " << static_cast<int>(lidar.status().link);
    EXPECT_FALSE(lidar.status().last_error.empty());
    // No scan while it is gone.
    lidar.takeScans();
    EXPECT_FALSE(
        lidar.waitUntil([&](const LidarDeviceStatus& s) { return s.scans > before.scans; }, 0.5));
    sim.openDevice();
    ASSERT_TRUE(test::reconnectsWithNewScans(lidar, before));
    EXPECT_EQ(lidar.status().link, LinkStatus::Connected);
    EXPECT_EQ(sim.stats().opens, 2u);
    EXPECT_TRUE(sim.stats().continuous) << "the driver set the new pty up again";
    scans = lidar.takeScans();
    ASSERT_FALSE(scans.empty());
    expectRoomScan(world, *scans.back().obs, 100, 50, false, /*check_angles=*/true);
    lidar.stop();
}

TEST(SickSerialSimulator, CorruptScansAndGarbageNeverBecomeScans) {
    const auto world = room();
    SickSerialSimulator sim(roomOptions(world));
    sim.start();
    LidarDevice lidar(sickParams(sim.devicePath(), 180, 50, true));
    lidar.start();
    ASSERT_TRUE(lidar.waitUntil([](const LidarDeviceStatus& s) { return s.scans >= 3; }, 5.0))
        << lidar.status().last_error;
    lidar.takeScans();
    const auto before = lidar.status();

    // Scans with every range at 7.77 m and a broken CRC; then noise, a well-formed frame that
    // is not a scan, a header with an absurd length, and a scan cut short.
    sim.corruptNextScans(3, 7.77);
    lms2xx::Bytes junk = {0x00, 0xFF, 0x06, 0x15, 0x80, 0x02, 0x00};
    const auto not_scan = lms2xx::frame(lms2xx::kSensorAddress, {0xB1, 0x01, 0x02, 0x10});
    junk.insert(junk.end(), not_scan.begin(), not_scan.end());
    for (std::uint8_t b : {0x02, 0x80, 0xFF, 0x7F}) junk.push_back(b);
    lms2xx::ScanData marker;
    marker.mm_mode = true;
    marker.ranges.assign(361, 7770);
    const auto cut = lms2xx::frame(lms2xx::kSensorAddress, lms2xx::scanPayload(marker));
    junk.insert(junk.end(), cut.begin(), cut.begin() + 300);
    sim.injectGarbage(junk);

    ASSERT_TRUE(lidar.waitUntil(
        [&](const LidarDeviceStatus& s) { return s.scans >= before.scans + 10; }, 5.0))
        << lidar.status().last_error;
    const auto st = sim.stats();
    EXPECT_EQ(st.corrupted_scans, 3u);
    const auto after = lidar.status();
    EXPECT_LE(after.scans, st.scans) << "more scans than good frames sent";
    const auto scans = lidar.takeScans();
    ASSERT_GE(scans.size(), 10u);
    for (const auto& s : scans) {
        const auto& obs = *s.obs;
        for (std::size_t i = 0; i < obs.getScanSize(); ++i)
            ASSERT_GT(std::fabs(obs.getScanRange(i) - 7.77f), 0.01f) << "a corrupt frame was read";
        expectRoomScan(world, obs, 180, 50, true, /*check_angles=*/true);
    }
    lidar.stop();
}
