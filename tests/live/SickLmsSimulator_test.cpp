// The CoLa-A simulator against MRPT's own CLMS100Eth over loopback TCP: the start-up sequence
// runs, scans arrive with MRPT's geometry (270 deg, 1081 beams) and the simulated ranges; no
// returns end up invalid through LidarDevice; a dropped connection is reported and recovered.
// Also the CoLa framing and telegram parsers on bad input. Every wait is a condition with a
// timeout that fails the test.
//
// Test-only time warp: CLMS100Eth::turnOn() polls "sRN STlms" with a fixed
// std::this_thread::sleep_for(10000ms) after every reply, even when the sensor is already
// ready, so each start-up idles 10 s. This executable defines nanosleep() (which libstdc++'s
// sleep_for calls, and which the dynamic linker binds MRPT's reference to) and shortens exactly
// that 10 s request to 20 ms; every other sleep passes through unchanged.
#include <rbpf/core/Errors.h>
#include <rbpf/live/ColaProtocol.h>
#include <rbpf/live/LidarDevice.h>
#include <rbpf/live/SickLmsSimulator.h>
#include <rbpf/sim/Lidar.h>
#include <rbpf/sim/World.h>

#include <mrpt/hwdrivers/CLMS100eth.h>

#include <gtest/gtest.h>

#include "LidarReconnect.h"
#include "LidarTestRoom.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <ctime>
#include <memory>
#include <string>
#include <vector>

std::atomic<int> g_warped_sleeps{0};

extern "C" int nanosleep(const struct timespec* req, struct timespec* rem) noexcept {
    struct timespec shortened = {0, 20000000};
    if (req && req->tv_sec == 10 && req->tv_nsec == 0) {
        ++g_warped_sleeps;
        req = &shortened;
    }
    return static_cast<int>(::syscall(SYS_nanosleep, req, rem));
}

using namespace rbpf::live;

namespace {

using test::kSensorX;
using test::kSensorY;
rbpf::sim::World room() { return test::lidarTestRoom(); }
// Beams in this sector (rad) return nothing (0); beyond max_range is also no return.
constexpr double kHoleFrom = 0.5, kHoleTo = 0.7, kFarFrom = -1.0, kFarTo = -0.9;

bool noReturn(double a) { return (a > kHoleFrom && a < kHoleTo) || (a > kFarFrom && a < kFarTo); }

SickLmsSimulatorOptions roomOptions(const rbpf::sim::World& w) {
    SickLmsSimulatorOptions o;
    o.reply_pad_bytes = 100;  // MRPT's start-up reads 100 bytes per reply (see the header)
    o.ranges = [&w](const std::vector<double>& angles, std::vector<double>& ranges) {
        for (std::size_t i = 0; i < angles.size(); ++i) {
            ranges[i] = rbpf::sim::castRay(w, kSensorX, kSensorY, angles[i], 20.0);
            if (angles[i] > kHoleFrom && angles[i] < kHoleTo) ranges[i] = 0.0;
            if (angles[i] > kFarFrom && angles[i] < kFarTo) ranges[i] = 25.0;  // > max_range
        }
    };
    return o;
}

// Checks `scan` against the room: geometry, every valid range, and the no-return sectors
// (`zero_valid`: what MRPT's own driver does with a 0 range, which it keeps as valid).
void expectRoomScan(const rbpf::sim::World& world, const mrpt::obs::CObservation2DRangeScan& scan,
                    bool zero_valid) {
    ASSERT_EQ(scan.getScanSize(), 1081u);  // -45..225 deg at 0.25 deg
    EXPECT_NEAR(scan.aperture, 4.712385, 1e-6);
    EXPECT_FALSE(scan.rightToLeft);
    const auto angles = SickLmsSimulator::mrptBeamAngles(1081);
    double worst = 0.0, worst_angle = 0.0;
    std::size_t holes = 0;
    for (std::size_t i = 0; i < scan.getScanSize(); ++i) {
        const double a = scan.getScanAngle(i);
        worst_angle = std::max(worst_angle, std::fabs(a - angles[i]));
        if (noReturn(a)) {
            ++holes;
            EXPECT_EQ(scan.getScanRangeValidity(i), zero_valid) << "beam " << i;
            EXPECT_EQ(scan.getScanRange(i), 0.0f) << "beam " << i;
            continue;
        }
        ASSERT_TRUE(scan.getScanRangeValidity(i)) << "beam " << i;
        const double truth = rbpf::sim::castRay(world, kSensorX, kSensorY, a, 20.0);
        worst = std::max(worst, std::fabs(scan.getScanRange(i) - truth));
    }
    EXPECT_LT(worst_angle, 1e-5) << "largest angle error (rad)";
    EXPECT_LT(worst, 0.0005 + 1e-5) << "largest range error (m): 1 mm encoding";
    EXPECT_EQ(holes,
              static_cast<std::size_t>(std::count_if(angles.begin(), angles.end(), noReturn)));
    EXPECT_GE(holes, 45u + 22u);  // 0.2 rad and 0.1 rad at 0.25 deg per beam
    // Beam 540 looks straight ahead, below the pillar: the far wall at x = 3.9, 2.4 m away;
    // beam 180 looks left (+90 deg): the wall at y = 2.9, 1.7 m away (MRPT: left to right).
    EXPECT_NEAR(scan.getScanRange(540), 2.4, 0.01);
    EXPECT_NEAR(scan.getScanAngle(180), M_PI / 2, 1e-5);
    EXPECT_NEAR(scan.getScanRange(180), 1.7, 0.01);
}

// A raw CoLa client: sends bytes, collects reply frames until `want` arrived or 2 s passed.
class RawClient {
   public:
    explicit RawClient(std::uint16_t port) {
        fd_ = ::socket(AF_INET, SOCK_STREAM, 0);
        sockaddr_in addr{};
        addr.sin_family = AF_INET;
        addr.sin_port = htons(port);
        addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
        connected_ = ::connect(fd_, reinterpret_cast<sockaddr*>(&addr), sizeof addr) == 0;
    }
    ~RawClient() { ::close(fd_); }
    bool connected() const { return connected_; }
    void send(const std::string& bytes) {
        ASSERT_EQ(::send(fd_, bytes.data(), bytes.size(), MSG_NOSIGNAL),
                  static_cast<ssize_t>(bytes.size()));
    }
    std::vector<std::string> frames(std::size_t want) {
        std::vector<std::string> out;
        const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(2);
        while (out.size() < want && std::chrono::steady_clock::now() < end) {
            while (auto f = splitter_.next()) out.push_back(*f);
            if (out.size() >= want) break;
            pollfd p{fd_, POLLIN, 0};
            if (::poll(&p, 1, 50) <= 0) continue;
            char buf[4096];
            const ssize_t n = ::recv(fd_, buf, sizeof buf, 0);
            if (n <= 0) break;
            splitter_.feed(buf, static_cast<std::size_t>(n));
        }
        return out;
    }

   private:
    int fd_ = -1;
    bool connected_ = false;
    cola::FrameSplitter splitter_{1 << 16};
};

std::vector<std::string> split(const std::string& s) {
    std::vector<std::string> out;
    std::size_t i = 0;
    while (i < s.size()) {
        const auto j = s.find(' ', i);
        out.push_back(s.substr(i, j == std::string::npos ? std::string::npos : j - i));
        if (j == std::string::npos) break;
        i = j + 1;
    }
    return out;
}

}  // namespace

TEST(ColaProtocol, FramesAndSplitsAStreamWithGarbageAndTruncation) {
    EXPECT_EQ(cola::frame("sRN STlms"), "\x02sRN STlms\x03");
    cola::FrameSplitter s(64);
    s.feed("noise\x03\x02sMN Run\x03\x02sRN LMD");  // garbage, a frame, half a frame
    auto f = s.next();
    ASSERT_TRUE(f);
    EXPECT_EQ(*f, "sMN Run");
    EXPECT_FALSE(s.next());  // truncated: pending, not an error
    EXPECT_EQ(s.garbage(), 6u);
    EXPECT_EQ(s.pending(), 8u);
    s.feed("scandata\x03");
    f = s.next();
    ASSERT_TRUE(f);
    EXPECT_EQ(*f, "sRN LMDscandata");
    // A frame cut by a new STX is dropped, the new one kept; a runaway frame is dropped.
    s.feed("\x02sRN ST\x02sRN STlms\x03");
    f = s.next();
    ASSERT_TRUE(f);
    EXPECT_EQ(*f, "sRN STlms");
    EXPECT_EQ(s.garbage(), 6u + 7u);
    s.feed("\x02" + std::string(100, 'x'));
    EXPECT_FALSE(s.next());
    EXPECT_EQ(s.pending(), 0u);
    s.feed("\x03\x02sMN Run\x03");
    f = s.next();
    ASSERT_TRUE(f);
    EXPECT_EQ(*f, "sMN Run");
}

TEST(ColaProtocol, ParsesTelegramsAndRejectsMalformedOnes) {
    const auto t = cola::parseTelegram("sMN mLMPsetscancfg +2500 +1 +2500 -450000 +2250000");
    ASSERT_TRUE(t);
    EXPECT_EQ(t->type, "sMN");
    EXPECT_EQ(t->name, "mLMPsetscancfg");
    const auto c = cola::parseScanConfig(*t);
    ASSERT_TRUE(c);
    EXPECT_EQ(c->frequency, 2500u);
    EXPECT_EQ(c->beams(), 1081u);
    EXPECT_DOUBLE_EQ(c->period(), 0.04);
    EXPECT_FALSE(cola::parseTelegram(""));
    EXPECT_FALSE(cola::parseTelegram("   "));
    EXPECT_FALSE(cola::parseTelegram("sRN"));
    EXPECT_FALSE(cola::parseTelegram("s1N STlms"));
    EXPECT_FALSE(cola::parseTelegram("\x01\xff\x7f garbage"));
    EXPECT_TRUE(cola::parseTelegram("sFA 2"));
    const auto bad = [](const std::string& body) {
        const auto tt = cola::parseTelegram(body);
        return tt && cola::parseScanConfig(*tt).has_value();
    };
    EXPECT_FALSE(bad("sMN mLMPsetscancfg +2500 +1 +2500 -450000"));           // short
    EXPECT_FALSE(bad("sMN mLMPsetscancfg +2500 +1 +25x0 -450000 +2250000"));  // not a number
    EXPECT_FALSE(bad("sMN mLMPsetscancfg +2500 +1 +0 -450000 +2250000"));     // no resolution
    EXPECT_FALSE(bad("sMN mLMPsetscancfg +2500 +1 +2500 +2250000 -450000"));  // stop < start
    EXPECT_FALSE(bad("sMN mLMPsetscancfg +2500 +1 +2500 -450000 +99999999999"));
    EXPECT_EQ(cola::hexSigned(-450000), "FFF92230");
    EXPECT_EQ(cola::parseHex("fff92230").value_or(0), 0xFFF92230u);
    EXPECT_FALSE(cola::parseHex("12G"));
    EXPECT_FALSE(cola::parseHex("123456789"));
}

TEST(ColaProtocol, ScanTelegramHasTheFieldsAtMrptsTokenPositions) {
    cola::ScanTelegram s;
    s.scan_counter = 0x2A;
    s.config.resolution = 5000;  // 0.5 deg: 541 beams
    s.ranges_mm.assign(s.config.beams(), 1234);
    s.ranges_mm[3] = 0;
    s.ranges_mm[4] = 0xFFFF;
    const std::string body = cola::scanData(s);
    const auto tok = split(body);
    ASSERT_EQ(tok.size(), 26u + 541u + 6u);
    EXPECT_EQ(tok[0], "sRA");  // CLMS100Eth's token numbers are 1-based
    EXPECT_EQ(tok[1], "LMDscandata");
    EXPECT_EQ(tok[5], "0");  // device status ok
    EXPECT_EQ(tok[8], "2A");
    EXPECT_EQ(tok[20], "DIST1");
    EXPECT_EQ(tok[23], "FFF92230");
    EXPECT_EQ(tok[24], "1388");
    EXPECT_EQ(tok[25], "21D");  // 541
    EXPECT_EQ(tok[26], "4D2");  // 1234 mm
    EXPECT_EQ(tok[29], "0");
    EXPECT_EQ(tok[30], "FFFF");
    const auto back = cola::parseScanData(body);
    ASSERT_TRUE(back);
    EXPECT_EQ(back->ranges_mm, s.ranges_mm);
    EXPECT_EQ(back->config.stop_angle, 2250000);
    EXPECT_EQ(back->scan_counter, 0x2Au);
    // Truncated anywhere, or a bad count or range, it is rejected, never read past its end.
    for (std::size_t cut = 0; cut < body.size(); cut += 97)
        EXPECT_FALSE(cola::parseScanData(body.substr(0, cut))) << "cut at " << cut;
    std::string wrong = body;
    wrong.replace(wrong.find(" 21D "), 5, " FFFFFFFF ");
    EXPECT_FALSE(cola::parseScanData(wrong));
    EXPECT_FALSE(cola::parseScanData("sRA STlms 7 0 8"));
}

TEST(SickLmsSimulator, AnswersTheSequenceAndSurvivesBadInput) {
    SickLmsSimulatorOptions o;
    o.config.resolution = 10000;  // 1 deg: 271 beams until the client configures it
    SickLmsSimulator sim(o);
    sim.start();
    auto client = std::make_unique<RawClient>(sim.port());
    RawClient& c = *client;
    ASSERT_TRUE(c.connected());
    // Scans are refused before LMCstartmeas; garbage and an unknown telegram are answered
    // or skipped, and a frame split over two writes is still read.
    c.send(
        "\x02sRN LMDscandata\x03"
        "garbage\r\n\x02sMN Frobnicate\x03\x02sRN ST");
    c.send("lms\x03");
    auto r = c.frames(3);
    ASSERT_EQ(r.size(), 3u);
    EXPECT_EQ(r[0], "sFA 6");
    EXPECT_EQ(r[1], "sFA 2");
    EXPECT_EQ(r[2].rfind("sRA STlms 3 ", 0), 0u) << r[2];  // idle
    c.send(cola::frame("sMN SetAccessMode 03 F4724744") +
           cola::frame("sMN mLMPsetscancfg +2500 +1 +5000 -450000 +2250000") +
           cola::frame("sWN LMDscandatacfg 01 00 0 1 0 00 00 0 0 0 0 +1") +
           cola::frame("sMN LMCstartmeas") + cola::frame("sRN STlms") +
           cola::frame("sRN LMDscandata"));
    r = c.frames(6);
    ASSERT_EQ(r.size(), 6u);
    EXPECT_EQ(r[0], "sAN SetAccessMode 1");  // unpadded by default: the real reply
    EXPECT_EQ(r[1], "sAN mLMPsetscancfg 0 9C4 1 1388 FFF92230 225510");
    EXPECT_EQ(r[2], "sWA LMDscandatacfg");
    EXPECT_EQ(r[3], "sAN LMCstartmeas 0");
    EXPECT_EQ(r[4].rfind("sRA STlms 7 ", 0), 0u) << r[4];
    auto scan = cola::parseScanData(r[5]);
    ASSERT_TRUE(scan);
    EXPECT_EQ(scan->ranges_mm, std::vector<std::uint16_t>(541, 1000));
    // Streaming: sEN LMDscandata 1 gives sSN scans at 25 Hz with rising counters.
    const auto t0 = std::chrono::steady_clock::now();
    c.send(cola::frame("sEN LMDscandata 1"));
    r = c.frames(6);
    const double dt = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    ASSERT_EQ(r.size(), 6u);
    EXPECT_EQ(r[0], "sEA LMDscandata 1");
    std::uint32_t counter = scan->scan_counter;
    for (std::size_t i = 1; i < r.size(); ++i) {
        const auto s = cola::parseScanData(r[i]);
        ASSERT_TRUE(s) << i;
        EXPECT_EQ(s->type, "sSN");
        EXPECT_EQ(s->scan_counter, counter + 1);
        counter = s->scan_counter;
    }
    EXPECT_GT(dt, 4 * 0.04 - 0.01);  // 5 scans, the first after 5 ms
    EXPECT_LT(dt, 1.0);
    // A truncated frame followed by disconnection does not hurt the server.
    c.send("\x02sRN LMDsc");
    const auto st = sim.stats();
    EXPECT_EQ(st.unknown, 1u);  // Frobnicate; sFA 6 answers a known telegram
    EXPECT_EQ(st.garbage_bytes, 9u);
    EXPECT_EQ(st.beams, 541u);
    EXPECT_TRUE(st.measuring);
    client.reset();  // hang up mid-frame
    RawClient again(sim.port());
    ASSERT_TRUE(again.connected());
    again.send(cola::frame("sRN STlms"));
    r = again.frames(1);
    ASSERT_EQ(r.size(), 1u) << "server did not go back to accept";
    EXPECT_EQ(r[0].rfind("sRA STlms", 0), 0u);
}

TEST(SickLmsSimulator, MrptLms100DriverReadsScansMatchingTheWorld) {
    const auto world = room();
    SickLmsSimulator simulator(roomOptions(world));
    simulator.start();

    mrpt::hwdrivers::CLMS100Eth laser("127.0.0.1", simulator.port());
    laser.setMinLoggingLevel(mrpt::system::LVL_ERROR);
    const int warped_before = g_warped_sleeps.load();
    const auto t0 = std::chrono::steady_clock::now();
    laser.initialize();  // connect, SetAccessMode, scan config, start, poll STlms
    const double startup =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    EXPECT_LT(startup, 2.0) << "start-up took " << startup << " s";
    EXPECT_EQ(g_warped_sleeps.load() - warped_before, 1) << "STlms was not polled exactly once";
    EXPECT_TRUE(simulator.stats().measuring);
    EXPECT_EQ(simulator.stats().beams, 1081u);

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
    expectRoomScan(world, scan, /*zero_valid=*/true);  // MRPT keeps 0 m (<= its 20 m max)
    laser.turnOff();
    const auto st = simulator.stats();
    EXPECT_GE(st.scans, 3u);
    EXPECT_EQ(st.unknown, 0u);
    EXPECT_EQ(st.garbage_bytes, 0u);
    EXPECT_EQ(st.connections, 1u);
}

TEST(SickLmsSimulator, LidarDeviceInvalidatesNoReturnsAndReconnectsAfterADrop) {
    const auto world = room();
    SickLmsSimulator simulator(roomOptions(world));
    simulator.start();

    LidarDeviceParams p;
    p.driver = "sick-lms100";
    p.port = "127.0.0.1:" + std::to_string(simulator.port());
    p.lost_timeout_s = 0.3;
    p.open_timeout_s = 2.0;
    p.reconnect_period_s = 0.1;
    LidarDevice lidar(p);
    lidar.start();
    ASSERT_TRUE(lidar.waitUntil([](const LidarDeviceStatus& s) { return s.scans >= 5; }, 5.0))
        << lidar.status().last_error;
    auto scans = lidar.takeScans();
    ASSERT_GE(scans.size(), 5u);
    expectRoomScan(world, *scans.back().obs, /*zero_valid=*/false);
    EXPECT_EQ(simulator.stats().connections, 1u);

    const auto before = lidar.status();
    EXPECT_EQ(before.lost_count, 0u);
    simulator.dropConnection();
    ASSERT_TRUE(test::reconnectsWithNewScans(lidar, before));
    EXPECT_GE(lidar.status().lost_count, 1u);
    EXPECT_GE(simulator.stats().connections, 2u);
    EXPECT_EQ(lidar.status().link, LinkStatus::Connected);
    scans = lidar.takeScans();
    ASSERT_FALSE(scans.empty());
    expectRoomScan(world, *scans.back().obs, /*zero_valid=*/false);
    lidar.stop();
}
