#include <rbpf/core/Errors.h>
#include <rbpf/live/SickSerialSimulator.h>
#include "PseudoTerminal.h"

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <mutex>
#include <thread>

#include <unistd.h>

namespace rbpf::live {

using namespace lms2xx;
namespace fs = std::filesystem;

namespace {
using Clock = std::chrono::steady_clock;
constexpr std::uint8_t kStatusOk = 0x10;   // the status byte CSickLaserSerial expects
constexpr std::size_t kConfigBytes = 33;   // 0x74/0x77 configuration block
constexpr std::size_t kMaxQueued = 16384;  // a full UART queue: further scans are dropped
const char kPassword[] = "SICK_LMS";

bool validScanConfig(int fov, int res) {
    if (fov != 100 && fov != 180) return false;
    if (res == 25) return fov == 100;  // 0.25 deg only over 100 deg (LMS2xx limit)
    return res == 50 || res == 100;
}

std::uint8_t lo(int v) { return static_cast<std::uint8_t>(v & 0xFF); }
std::uint8_t hi(int v) { return static_cast<std::uint8_t>((v >> 8) & 0xFF); }
}  // namespace

struct SickSerialSimulator::Impl {
    SickSerialSimulatorOptions opt;
    mutable std::mutex mutex;
    std::atomic<bool> running{false};
    std::thread thread;

    int master = -1;
    std::string slave;
    FrameSplitter splitter{1024};
    Bytes out;      // bytes waiting for the line
    Bytes garbage;  // injected before the next scan
    unsigned corrupt = 0;
    double marker_m = 7.77;
    Clock::time_point next_scan;
    SickSerialSimulatorStats stats;

    void openPty();   // under mutex
    void closePty();  // under mutex
    void powerOn();   // under mutex: the state a sensor boots into
    void poll();      // under mutex
    void handle(const Frame& f);
    void reply(const Bytes& payload);
    void sendScan();
    void run();
};

void SickSerialSimulator::Impl::powerOn() {
    stats.continuous = false;
    stats.installation_mode = false;
    stats.mm_mode = opt.mm_mode;
    stats.fov_deg = opt.fov_deg;
    stats.res_cdeg = opt.res_cdeg;
    stats.baud = 9600;
    splitter.clear();
    out.clear();
}

void SickSerialSimulator::Impl::openPty() {
    // Raw matters here: binary telegrams carry 0x0A, 0x0D, 0x11, 0x13.
    master = detail::openRawPty("simulated sick", slave);
    ++stats.opens;
    powerOn();
    if (opt.link_path.empty()) return;
    const std::string error = detail::replaceSymlink(opt.link_path, slave);
    if (!error.empty()) {
        closePty();
        throw IoError::at(opt.link_path, 0, "simulated sick: cannot create link: " + error);
    }
}

void SickSerialSimulator::Impl::closePty() {
    if (!opt.link_path.empty()) {
        std::error_code ec;
        fs::remove(opt.link_path, ec);
    }
    if (master >= 0) ::close(master);
    master = -1;
    powerOn();
}

void SickSerialSimulator::Impl::reply(const Bytes& payload) {
    out.push_back(kAck);
    const Bytes f = frame(kSensorAddress, payload);
    out.insert(out.end(), f.begin(), f.end());
}

void SickSerialSimulator::Impl::handle(const Frame& f) {
    ++stats.telegrams;
    const Bytes& p = f.payload;
    const std::uint8_t cmd = p[0];
    if (cmd == 0x20 && p.size() >= 2) {  // operating mode
        bool ok = true;
        switch (p[1]) {
            case 0x00:
                ok = p.size() == 2 + std::strlen(kPassword) &&
                     std::memcmp(p.data() + 2, kPassword, std::strlen(kPassword)) == 0;
                if (ok) stats.installation_mode = true;
                break;
            case 0x24:
                stats.continuous = true;
                next_scan = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                               std::chrono::duration<double>(opt.period_s));
                break;
            case 0x25:
                stats.continuous = false;
                stats.installation_mode = false;
                break;
            case 0x40:
                stats.baud = 38400;
                break;
            case 0x41:
                stats.baud = 19200;
                break;
            case 0x42:
                stats.baud = 9600;
                break;
            case 0x48:
                stats.baud = 500000;
                break;
            default:
                ok = false;
        }
        reply({0xA0, static_cast<std::uint8_t>(ok ? 0x00 : 0x01), kStatusOk});
    } else if (cmd == 0x31 && p.size() == 1) {  // status
        const std::string version = "LMS200;SIM2XX";
        Bytes r(version.size() + 2, kStatusOk);
        r[0] = 0xB1;
        std::copy(version.begin(), version.end(), r.begin() + 1);
        reply(r);
    } else if (cmd == 0x74 && p.size() == 1) {  // read configuration
        Bytes r(1 + kConfigBytes + 1, 0x00);
        r[0] = 0xF4;
        r[6] = stats.mm_mode ? 0x06 : 0x00;  // measuring range / mode
        r[7] = stats.mm_mode ? 0x01 : 0x00;  // unit: 0 cm, 1 mm
        r.back() = kStatusOk;
        reply(r);
    } else if (cmd == 0x77 && p.size() == 1 + kConfigBytes + 1) {  // write configuration
        const bool ok = stats.installation_mode;
        if (ok) stats.mm_mode = p[7] == 0x01;
        Bytes r(2 + kConfigBytes + 1, kStatusOk);
        r[0] = 0xF7;
        r[1] = ok ? 0x01 : 0x00;
        std::copy(p.begin() + 1, p.begin() + 1 + kConfigBytes, r.begin() + 2);
        reply(r);
    } else if (cmd == 0x3B && p.size() == 5) {  // FOV and resolution
        const int fov = p[1] | (p[2] << 8), res = p[3] | (p[4] << 8);
        const bool ok = validScanConfig(fov, res);
        if (ok) {
            stats.fov_deg = fov;
            stats.res_cdeg = res;
        }
        reply({0xBB, static_cast<std::uint8_t>(ok ? 0x01 : 0x00), lo(stats.fov_deg),
               hi(stats.fov_deg), lo(stats.res_cdeg), hi(stats.res_cdeg), kStatusOk});
    } else {
        ++stats.naks;
        out.push_back(kNak);
    }
}

void SickSerialSimulator::Impl::sendScan() {
    const auto angles = beamAngles(stats.fov_deg, stats.res_cdeg);
    std::vector<double> metres(angles.size(), 1.0);
    if (opt.ranges) opt.ranges(angles, metres);
    ScanData s;
    s.mm_mode = stats.mm_mode;
    s.status = kStatusOk;
    s.ranges.resize(angles.size());
    const bool bad = corrupt > 0;
    for (std::size_t i = 0; i < angles.size(); ++i)
        s.ranges[i] = encodeRange(bad ? marker_m : metres[i], s.mm_mode);
    Bytes f = frame(kSensorAddress, scanPayload(s));
    if (bad) {
        f.back() ^= 0xA5;
        --corrupt;
    }
    if (out.size() + garbage.size() + f.size() > kMaxQueued) return;  // nobody reads the line
    out.insert(out.end(), garbage.begin(), garbage.end());
    garbage.clear();
    out.insert(out.end(), f.begin(), f.end());
    ++(bad ? stats.corrupted_scans : stats.scans);
}

void SickSerialSimulator::Impl::poll() {
    if (master < 0) return;
    std::uint8_t buf[512];
    for (;;) {
        const ssize_t n = ::read(master, buf, sizeof buf);
        if (n <= 0) break;  // EAGAIN: nothing more; EIO: no slave open
        splitter.feed(buf, static_cast<std::size_t>(n));
    }
    const std::uint64_t bad_before = splitter.badCrc();
    while (auto f = splitter.next()) {
        if (f->address != kHostAddress || f->payload.empty()) {
            ++stats.naks;
            out.push_back(kNak);
            continue;
        }
        handle(*f);
    }
    for (std::uint64_t i = bad_before; i < splitter.badCrc(); ++i) {
        ++stats.naks;
        out.push_back(kNak);
    }
    stats.bad_crc_received = splitter.badCrc();
    stats.garbage_bytes = splitter.garbage();
    const auto now = Clock::now();
    if (stats.continuous && now >= next_scan) {
        const auto period = std::chrono::duration_cast<Clock::duration>(
            std::chrono::duration<double>(opt.period_s));
        next_scan += period;
        if (now > next_scan + 5 * period) next_scan = now + period;  // machine busy: resync
        sendScan();
    }
    if (!out.empty()) {
        const ssize_t n = ::write(master, out.data(), out.size());
        if (n > 0) out.erase(out.begin(), out.begin() + n);
    }
}

void SickSerialSimulator::Impl::run() {
    while (running) {
        {
            std::lock_guard<std::mutex> lock(mutex);
            poll();
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
}

SickSerialSimulator::SickSerialSimulator(SickSerialSimulatorOptions options)
    : impl_(std::make_unique<Impl>()) {
    if (!(options.period_s > 0)) throw ConfigError("sick_serial_simulator.period_s: must be > 0");
    if (!validScanConfig(options.fov_deg, options.res_cdeg))
        throw ConfigError(
            "sick_serial_simulator.fov_deg/res_cdeg: not an LMS2xx mode (180 or 100 deg at "
            "100 or 50, or 100 deg at 25)");
    impl_->opt = std::move(options);
    impl_->powerOn();
}

SickSerialSimulator::~SickSerialSimulator() {
    stop();
    std::lock_guard<std::mutex> lock(impl_->mutex);
    impl_->closePty();
}

void SickSerialSimulator::start() {
    if (impl_->running) return;
    {
        std::lock_guard<std::mutex> lock(impl_->mutex);
        if (impl_->master < 0) impl_->openPty();
    }
    impl_->running = true;
    impl_->thread = std::thread([this] { impl_->run(); });
}

void SickSerialSimulator::stop() {
    impl_->running = false;
    if (impl_->thread.joinable()) impl_->thread.join();
}

std::string SickSerialSimulator::devicePath() const {
    std::lock_guard<std::mutex> lock(impl_->mutex);
    return impl_->opt.link_path.empty() ? impl_->slave : impl_->opt.link_path;
}

void SickSerialSimulator::closeDevice() {
    std::lock_guard<std::mutex> lock(impl_->mutex);
    impl_->closePty();
}

void SickSerialSimulator::openDevice() {
    std::lock_guard<std::mutex> lock(impl_->mutex);
    if (impl_->master < 0) impl_->openPty();
}

bool SickSerialSimulator::deviceOpen() const {
    std::lock_guard<std::mutex> lock(impl_->mutex);
    return impl_->master >= 0;
}

void SickSerialSimulator::injectGarbage(const Bytes& bytes) {
    std::lock_guard<std::mutex> lock(impl_->mutex);
    impl_->garbage.insert(impl_->garbage.end(), bytes.begin(), bytes.end());
}

void SickSerialSimulator::corruptNextScans(unsigned n, double marker_m) {
    std::lock_guard<std::mutex> lock(impl_->mutex);
    impl_->corrupt += n;
    impl_->marker_m = marker_m;
}

SickSerialSimulatorStats SickSerialSimulator::stats() const {
    std::lock_guard<std::mutex> lock(impl_->mutex);
    return impl_->stats;
}

std::vector<double> SickSerialSimulator::beamAngles(int fov_deg, int res_cdeg) {
    const int n = fov_deg * 100 / res_cdeg + 1;
    std::vector<double> a(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i)
        a[static_cast<std::size_t>(i)] = (-fov_deg * 50.0 + i * res_cdeg) * M_PI / 18000.0;
    return a;
}

}  // namespace rbpf::live
