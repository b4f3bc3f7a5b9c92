#include "LoopbackListener.h"

#include <rbpf/core/Errors.h>
#include <rbpf/live/SickLmsSimulator.h>

#include <mrpt/core/Clock.h>

#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstring>
#include <mutex>
#include <string>
#include <thread>

namespace rbpf::live {

namespace {
using Clock = std::chrono::steady_clock;
constexpr double kMrptAperture = 4.712385;  // CLMS100Eth's APPERTURE (270 deg)

bool sendAll(int fd, const std::string& data) {
    std::size_t done = 0;
    while (done < data.size()) {
        const ssize_t n = ::send(fd, data.data() + done, data.size() - done, MSG_NOSIGNAL);
        if (n <= 0) return false;
        done += static_cast<std::size_t>(n);
    }
    return true;
}
}  // namespace

struct SickLmsSimulator::Impl {
    SickLmsSimulatorOptions opt;
    int listen_fd = -1;
    std::uint16_t bound_port = 0;
    std::thread thread;
    std::atomic<bool> running{false};
    std::atomic<bool> drop{false};
    std::atomic<bool> connected{false};
    mutable std::mutex mutex;
    SickLmsSimulatorStats stats;
    Clock::time_point epoch = Clock::now();

    // Per-connection state.
    cola::ScanConfig config;
    bool measuring = false;
    bool subscribed = false;
    std::uint32_t telegram_counter = 0, scan_counter = 0;
    Clock::time_point next_scan;

    void run();
    void serve(int fd);
    std::string handle(const cola::Telegram& t);
    std::string reply(const std::string& body) const;
    std::string scan(const char* type);
    void count(std::uint64_t SickLmsSimulatorStats::*field, std::uint64_t n = 1) {
        std::lock_guard<std::mutex> lock(mutex);
        stats.*field += n;
    }
};

SickLmsSimulator::SickLmsSimulator(SickLmsSimulatorOptions options)
    : impl_(std::make_unique<Impl>()) {
    impl_->opt = std::move(options);
}

SickLmsSimulator::~SickLmsSimulator() { stop(); }

void SickLmsSimulator::start() {
    if (impl_->running) return;
    const int fd = detail::listenOnLoopback(impl_->opt.port, "SICK simulator", impl_->bound_port);
    impl_->listen_fd = fd;
    impl_->running = true;
    impl_->thread = std::thread([this] { impl_->run(); });
}

void SickLmsSimulator::stop() {
    if (!impl_->running.exchange(false)) return;
    if (impl_->thread.joinable()) impl_->thread.join();
    ::close(impl_->listen_fd);
    impl_->listen_fd = -1;
}

std::uint16_t SickLmsSimulator::port() const { return impl_->bound_port; }
void SickLmsSimulator::dropConnection() { impl_->drop = true; }
bool SickLmsSimulator::clientConnected() const { return impl_->connected; }

SickLmsSimulatorStats SickLmsSimulator::stats() const {
    std::lock_guard<std::mutex> lock(impl_->mutex);
    return impl_->stats;
}

std::vector<double> SickLmsSimulator::mrptBeamAngles(std::size_t n) {
    std::vector<double> angles(n, 0.0);
    if (n < 2) return angles;
    const double step = kMrptAperture / static_cast<double>(n - 1);
    for (std::size_t i = 0; i < n; ++i)
        angles[i] = kMrptAperture / 2 - static_cast<double>(i) * step;
    return angles;
}

void SickLmsSimulator::Impl::run() {
    while (running) {
        pollfd p{listen_fd, POLLIN, 0};
        if (::poll(&p, 1, 50) <= 0) continue;
        const int fd = ::accept(listen_fd, nullptr, nullptr);
        if (fd < 0) continue;
        const int one = 1;
        ::setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
        config = opt.config;
        measuring = subscribed = false;
        {
            std::lock_guard<std::mutex> lock(mutex);
            ++stats.connections;
            stats.measuring = false;
            stats.beams = config.beams();
        }
        drop = false;
        connected = true;
        serve(fd);
        connected = false;
        ::close(fd);
    }
}

void SickLmsSimulator::Impl::serve(int fd) {
    cola::FrameSplitter splitter;
    std::size_t garbage_seen = 0;
    while (running && !drop) {
        int wait_ms = 20;
        if (subscribed && measuring) {
            const auto now = Clock::now();
            if (now >= next_scan) {
                if (!sendAll(fd, cola::frame(scan("sSN")))) return;
                const auto period = std::chrono::duration_cast<Clock::duration>(
                    std::chrono::duration<double>(config.period()));
                next_scan += period;
                if (next_scan < now) next_scan = now + period;  // fell behind: no burst
                continue;
            }
            wait_ms = static_cast<int>(
                          std::chrono::duration_cast<std::chrono::milliseconds>(next_scan - now)
                              .count()) +
                      1;
        }
        pollfd p{fd, POLLIN, 0};
        const int r = ::poll(&p, 1, std::min(wait_ms, 20));
        if (r < 0) return;
        if (r == 0) continue;
        char buf[512];
        const ssize_t n = ::recv(fd, buf, sizeof buf, 0);
        if (n <= 0) return;  // client hung up
        splitter.feed(buf, static_cast<std::size_t>(n));
        while (auto body = splitter.next()) {
            count(&SickLmsSimulatorStats::telegrams);
            const auto t = cola::parseTelegram(*body);
            std::string out;
            if (t) out = handle(*t);
            if (out.empty()) {
                count(&SickLmsSimulatorStats::unknown);
                out = reply("sFA 2");
            }
            if (!sendAll(fd, out)) return;
        }
        if (splitter.garbage() != garbage_seen) {
            count(&SickLmsSimulatorStats::garbage_bytes, splitter.garbage() - garbage_seen);
            garbage_seen = splitter.garbage();
        }
    }
}

std::string SickLmsSimulator::Impl::reply(const std::string& body) const {
    std::string padded = body;
    if (opt.reply_pad_bytes > body.size() + 2)
        padded.append(opt.reply_pad_bytes - body.size() - 2, ' ');
    return cola::frame(padded);
}

// Telegram dispatch (HARDWARE.md 2.3); an empty result means "unknown" (sFA 2).
std::string SickLmsSimulator::Impl::handle(const cola::Telegram& t) {
    const std::string key = t.type + " " + t.name;
    if (key == "sMN SetAccessMode") return reply("sAN SetAccessMode 1");
    if (key == "sMN mLMPsetscancfg") {
        const auto c = cola::parseScanConfig(t);
        if (!c || c->beams() == 0) return reply("sAN mLMPsetscancfg 4");  // bad scan area
        config = *c;
        {
            std::lock_guard<std::mutex> lock(mutex);
            stats.beams = config.beams();
        }
        return reply("sAN mLMPsetscancfg 0 " + cola::hex(config.frequency) + " 1 " +
                     cola::hex(config.resolution) + " " + cola::hexSigned(config.start_angle) +
                     " " + cola::hexSigned(config.stop_angle));
    }
    if (key == "sWN LMDscandatacfg") return reply("sWA LMDscandatacfg");
    if (key == "sMN LMCstartmeas" || key == "sMN LMCstopmeas") {
        measuring = t.name == "LMCstartmeas";
        if (!measuring) subscribed = false;
        std::lock_guard<std::mutex> lock(mutex);
        stats.measuring = measuring;
        return reply("sAN " + t.name + " 0");
    }
    if (key == "sMN Run") return reply("sAN Run 1");
    if (key == "sRN STlms")  // 7: ready for measurement, 3: idle
        return reply(std::string("sRA STlms ") + (measuring ? "7" : "3") +
                     " 0 8 00:00:00 8 01.01.2026 0 0 0");
    if (key == "sRN LMDscandata") {
        if (!measuring) return reply("sFA 6");
        return cola::frame(scan("sRA"));
    }
    if (key == "sEN LMDscandata") {
        if (t.args.size() != 1 || (t.args[0] != "0" && t.args[0] != "1")) return {};
        subscribed = t.args[0] == "1";
        next_scan = Clock::now() + std::chrono::milliseconds(5);
        return reply("sEA LMDscandata " + t.args[0]);
    }
    return {};
}

std::string SickLmsSimulator::Impl::scan(const char* type) {
    const std::size_t n = config.beams();
    const auto angles = mrptBeamAngles(n);
    std::vector<double> metres(n, 1.0);
    if (opt.ranges) opt.ranges(angles, metres);
    cola::ScanTelegram s;
    s.type = type;
    s.config = config;
    s.telegram_counter = ++telegram_counter;
    s.scan_counter = ++scan_counter;
    const auto us = std::chrono::duration_cast<std::chrono::microseconds>(Clock::now() - epoch);
    s.time_since_startup_us = static_cast<std::uint32_t>(us.count());
    s.time_of_transmission_us = s.time_since_startup_us;
    s.ranges_mm.reserve(n);
    for (const double r : metres) {
        const bool ok = std::isfinite(r) && r > 0 && r <= opt.max_range;
        const double mm = ok ? std::round(r * 1000.0) : 0.0;
        s.ranges_mm.push_back(static_cast<std::uint16_t>(std::min(mm, 65535.0)));
    }
    std::lock_guard<std::mutex> lock(mutex);
    ++stats.scans;
    stats.last_scan_time = mrpt::Clock::nowDouble();
    return cola::scanData(s);
}

}  // namespace rbpf::live
