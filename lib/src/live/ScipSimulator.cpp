#include "LoopbackListener.h"

#include <rbpf/core/Errors.h>
#include <rbpf/live/ScipSimulator.h>
#include "PseudoTerminal.h"

#include <mrpt/core/Clock.h>

#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstring>
#include <filesystem>
#include <mutex>
#include <string>
#include <thread>

namespace rbpf::live {

namespace {
using Clock = std::chrono::steady_clock;

bool retryable() { return errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR; }

// Writes `data` to a blocking socket or a non-blocking pty master; false once the peer is gone.
// A pty nobody reads for 200 ms (its ~64 kB queue full) loses the rest, as a UART would.
bool sendAll(int fd, const std::string& data, bool socket) {
    const auto give_up = Clock::now() + std::chrono::milliseconds(200);
    std::size_t done = 0;
    while (done < data.size()) {
        const char* p = data.data() + done;
        const std::size_t left = data.size() - done;
        const ssize_t n = socket ? ::send(fd, p, left, MSG_NOSIGNAL) : ::write(fd, p, left);
        if (n > 0) {
            done += static_cast<std::size_t>(n);
            continue;
        }
        if (n < 0 && retryable() && !socket) {
            if (Clock::now() > give_up) return true;
            pollfd w{fd, POLLOUT, 0};
            ::poll(&w, 1, 20);
            continue;
        }
        return false;
    }
    return true;
}

ssize_t receive(int fd, char* buf, std::size_t n, bool socket) {
    return socket ? ::recv(fd, buf, n, 0) : ::read(fd, buf, n);
}
}  // namespace

struct ScipSimulator::Impl {
    ScipSimulatorOptions opt;
    bool serial = false;  // opt.serial_link set
    int listen_fd = -1;
    std::uint16_t bound_port = 0;
    std::thread thread;
    std::atomic<bool> running{false};
    std::atomic<bool> drop{false};
    std::atomic<bool> refuse{false};
    std::atomic<bool> connected{false};
    mutable std::mutex mutex;
    ScipSimulatorStats stats;
    Clock::time_point epoch = Clock::now();

    // Serial link: the pty master is created by start()/openDevice() and closed only by the
    // server thread while it runs (closeDevice() asks through `unplug` and waits on `closed`).
    int master = -1;  // under mutex
    std::atomic<bool> unplug{false};
    std::condition_variable closed;

    // Per-connection state (IDLE -> LASER_ON -> STREAMING -> IDLE, HARDWARE.md 3.5).
    bool laser_on = false;
    bool streaming = false;
    std::string stream_echo;
    std::uint32_t first = 0, last = 0;
    bool intensity = false;
    unsigned skip = 0;
    Clock::time_point next_frame;
    // Frames made but not yet written (opt.batch_s), and when each was made.
    std::string held;
    std::uint64_t held_frames = 0;
    std::vector<double> held_made;
    Clock::time_point next_flush;

    void run();
    void runSerial();
    void openPty();   // under mutex
    void closePty();  // under mutex
    void serve(int fd);
    std::string handle(const std::string& line);
    std::string frame();
};

ScipSimulator::ScipSimulator(ScipSimulatorOptions options) : impl_(std::make_unique<Impl>()) {
    impl_->opt = std::move(options);
}

ScipSimulator::~ScipSimulator() {
    stop();
    std::lock_guard<std::mutex> lock(impl_->mutex);
    impl_->closePty();
}

void ScipSimulator::start() {
    if (impl_->running) return;
    impl_->serial = !impl_->opt.serial_link.empty();
    if (impl_->serial) {
        if (impl_->opt.serial_link.front() != '/')
            throw ConfigError("scip_simulator.serial_link: must be an absolute path, got '" +
                              impl_->opt.serial_link + "'");
        std::lock_guard<std::mutex> lock(impl_->mutex);
        if (impl_->master < 0) impl_->openPty();
    } else {
        const int fd =
            detail::listenOnLoopback(impl_->opt.port, "SCIP simulator", impl_->bound_port);
        impl_->listen_fd = fd;
    }
    impl_->running = true;
    impl_->thread = std::thread([this] { impl_->run(); });
}

void ScipSimulator::stop() {
    if (!impl_->running.exchange(false)) return;
    if (impl_->thread.joinable()) impl_->thread.join();
    if (impl_->serial) {
        std::lock_guard<std::mutex> lock(impl_->mutex);
        impl_->closePty();
        impl_->unplug = false;
        impl_->closed.notify_all();
    } else {
        ::close(impl_->listen_fd);
        impl_->listen_fd = -1;
    }
}

std::string ScipSimulator::reply(const std::string& command_line) {
    return impl_->handle(command_line);
}

std::uint16_t ScipSimulator::port() const { return impl_->bound_port; }
std::string ScipSimulator::devicePath() const { return impl_->opt.serial_link; }

void ScipSimulator::closeDevice() {
    std::unique_lock<std::mutex> lock(impl_->mutex);
    if (impl_->master < 0) return;
    if (!impl_->running) {
        impl_->closePty();
        return;
    }
    impl_->unplug = true;
    impl_->closed.wait(lock, [this] { return impl_->master < 0 || !impl_->running; });
}

void ScipSimulator::openDevice() {
    std::lock_guard<std::mutex> lock(impl_->mutex);
    if (impl_->serial && impl_->master < 0) impl_->openPty();
}

bool ScipSimulator::deviceOpen() const {
    std::lock_guard<std::mutex> lock(impl_->mutex);
    return impl_->master >= 0;
}
void ScipSimulator::dropConnection() { impl_->drop = true; }
void ScipSimulator::setRefuseClients(bool refuse) { impl_->refuse = refuse; }
bool ScipSimulator::clientConnected() const { return impl_->connected; }

ScipSimulatorStats ScipSimulator::stats() const {
    std::lock_guard<std::mutex> lock(impl_->mutex);
    return impl_->stats;
}

std::vector<double> ScipSimulator::mrptBeamAngles(const scip::SensorModel& m, std::uint32_t first,
                                                  std::uint32_t last) {
    const std::size_t n = last >= first ? last - first + 1 : 0;
    std::vector<double> angles(n, 0.0);
    if (n < 2) return angles;
    const double aperture = static_cast<double>(n) * 2.0 * M_PI / m.ares;
    for (std::size_t i = 0; i < n; ++i)
        angles[i] = -aperture / 2 + static_cast<double>(i) * aperture / static_cast<double>(n - 1);
    return angles;
}

void ScipSimulator::Impl::openPty() {
    std::string slave;
    const int fd = detail::openRawPty("SCIP simulator", slave);
    const std::string error = detail::replaceSymlink(opt.serial_link, slave);
    if (!error.empty()) {
        ::close(fd);
        throw IoError::at(opt.serial_link, 0, "SCIP simulator: cannot create link: " + error);
    }
    master = fd;
    ++stats.opens;
}

void ScipSimulator::Impl::closePty() {
    if (master < 0) return;
    std::error_code ec;
    std::filesystem::remove(opt.serial_link, ec);
    ::close(master);
    master = -1;
}

void ScipSimulator::Impl::run() {
    if (serial) {
        runSerial();
        return;
    }
    while (running) {
        pollfd p{listen_fd, POLLIN, 0};
        if (::poll(&p, 1, 50) <= 0) continue;
        const int fd = ::accept(listen_fd, nullptr, nullptr);
        if (fd < 0) continue;
        {
            std::lock_guard<std::mutex> lock(mutex);
            ++stats.connections;
        }
        if (refuse) {
            ::close(fd);
            continue;
        }
        const int one = 1;
        ::setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
        drop = false;
        connected = true;
        serve(fd);
        connected = false;
        ::close(fd);
    }
}

// The tty counts as connected while a slave is open (the master polls POLLHUP otherwise).
void ScipSimulator::Impl::runSerial() {
    while (running) {
        int fd = -1;
        {
            std::lock_guard<std::mutex> lock(mutex);
            if (unplug) {
                closePty();
                unplug = false;
                closed.notify_all();
            }
            fd = master;
        }
        pollfd p{fd, POLLIN, 0};
        if (fd < 0 || ::poll(&p, 1, 10) < 0 || (p.revents & (POLLHUP | POLLERR | POLLNVAL))) {
            std::this_thread::sleep_for(std::chrono::milliseconds(10));
            continue;
        }
        if (refuse) {
            char buf[512];
            while (::read(fd, buf, sizeof buf) > 0) {
            }
            continue;
        }
        {
            std::lock_guard<std::mutex> lock(mutex);
            ++stats.connections;
        }
        drop = false;
        connected = true;
        serve(fd);
        connected = false;
    }
}

// One client session over a socket or the pty master; returns when the peer hangs up, the
// connection is dropped or the device unplugged.
void ScipSimulator::Impl::serve(int fd) {
    const bool socket = !serial;
    laser_on = streaming = false;
    held.clear();
    held_frames = 0;
    held_made.clear();
    next_flush = Clock::now();
    std::string buffer;
    while (running && !drop && !unplug) {
        int wait_ms = 20;
        if (streaming) {
            const auto now = Clock::now();
            if (now >= next_frame) {
                held_made.push_back(mrpt::Clock::nowDouble());
                held += frame();
                ++held_frames;
                const auto period = std::chrono::duration_cast<Clock::duration>(
                    std::chrono::duration<double>(opt.model.period() * (skip + 1)));
                next_frame += period;
                if (next_frame < now) next_frame = now + period;  // fell behind: no burst
            }
            if (held_frames && now >= next_flush) {
                {
                    // Before the frames go out: a reader may hold a scan of them, and ask when it
                    // was made, before this thread runs again after the write.
                    std::lock_guard<std::mutex> lock(mutex);
                    stats.last_frame_time = held_made.back();
                    auto& recent = stats.recent_frame_times;
                    recent.insert(recent.end(), held_made.begin(), held_made.end());
                    if (recent.size() > kRecentFrames)
                        recent.erase(recent.begin(),
                                     recent.end() - static_cast<std::ptrdiff_t>(kRecentFrames));
                }
                if (!sendAll(fd, held, socket)) return;
                {
                    std::lock_guard<std::mutex> lock(mutex);
                    stats.frames += held_frames;
                }
                held_made.clear();
                held.clear();
                held_frames = 0;
                // A fixed schedule, as a USB adapter's latency timer: its phase against the
                // scans drifts unless batch_s is a multiple of the scan period.
                next_flush += std::chrono::duration_cast<Clock::duration>(
                    std::chrono::duration<double>(opt.batch_s));
                if (next_flush < now) next_flush = now;
                continue;
            }
            const auto due = held_frames ? std::min(next_frame, next_flush) : next_frame;
            wait_ms =
                static_cast<int>(
                    std::chrono::duration_cast<std::chrono::milliseconds>(due - now).count()) +
                1;
        }
        pollfd p{fd, POLLIN, 0};
        const int r = ::poll(&p, 1, std::min(wait_ms, 20));
        if (r < 0) return;
        if (r == 0) continue;
        if (!(p.revents & POLLIN)) return;  // hung up (pty: the host closed the tty)
        char buf[512];
        const ssize_t n = receive(fd, buf, sizeof buf, socket);
        if (n < 0 && retryable()) continue;
        if (n <= 0) return;  // client hung up (pty: EIO)
        buffer.append(buf, static_cast<std::size_t>(n));
        std::size_t lf;
        while ((lf = buffer.find('\n')) != std::string::npos) {
            std::string line = buffer.substr(0, lf);
            buffer.erase(0, lf + 1);
            if (!line.empty() && line.back() == '\r') line.pop_back();
            if (line.empty()) continue;
            if (!sendAll(fd, handle(line), socket)) return;
        }
    }
}

// Command dispatch (HARDWARE.md 3.4); every reply is written in one piece, between frames.
std::string ScipSimulator::Impl::handle(const std::string& line) {
    {
        std::lock_guard<std::mutex> lock(mutex);
        ++stats.commands;
    }
    const std::string cmd = line.substr(0, std::min<std::size_t>(2, line.size()));
    if (cmd == "QT") {
        streaming = false;
        laser_on = false;
        return scip::reply(line, "00");
    }
    if (line == "SCIP2.0" || cmd == "SS" || cmd == "HS" || cmd == "CR" || cmd == "RS")
        return scip::reply(line, "00");
    if (cmd == "BM") {
        const bool was_on = laser_on;
        laser_on = true;
        return scip::reply(line, was_on ? "02" : "00");
    }
    if (cmd == "PP") return scip::ppReply(line, opt.model);
    if (cmd == "VV" || cmd == "II") return scip::vvReply(line);
    if (cmd == "MD" || cmd == "ME") {
        // MD ssss eeee cc i nn: first, last, cluster, interval, number of scans.
        if (line.size() != 15) return scip::reply(line, "04");
        const auto num = [&](std::size_t pos, std::size_t n) {
            return static_cast<std::uint32_t>(
                std::strtoul(line.substr(pos, n).c_str(), nullptr, 10));
        };
        const std::uint32_t f = num(2, 4), l = num(6, 4), cluster = num(10, 2);
        if (f < opt.model.amin || l > opt.model.amax || f > l) return scip::reply(line, "04");
        if (cluster > 1) return scip::reply(line, "03");
        first = f;
        last = l;
        skip = num(12, 1);
        intensity = cmd == "ME";
        stream_echo = line;
        laser_on = streaming = true;
        next_frame = Clock::now() + std::chrono::milliseconds(5);
        return scip::reply(line, "00");
    }
    {
        std::lock_guard<std::mutex> lock(mutex);
        ++stats.unknown;
    }
    return scip::reply(line, "0E");
}

std::string ScipSimulator::Impl::frame() {
    // The scan's time is when its ranges are taken: before casting them, however long that takes.
    const auto ms = std::chrono::duration_cast<std::chrono::milliseconds>(Clock::now() - epoch);
    const auto angles = mrptBeamAngles(opt.model, first, last);
    std::vector<double> metres(angles.size(), 1.0);
    if (opt.ranges) opt.ranges(angles, metres);
    std::vector<std::uint32_t> mm;
    mm.reserve(angles.size() * (intensity ? 2 : 1));
    for (const double r : metres) {
        const double v = std::isfinite(r) ? std::round(r * 1000.0) : 0.0;
        mm.push_back(
            v < opt.model.dmin_mm || v > opt.model.dmax_mm ? 0u : static_cast<std::uint32_t>(v));
        if (intensity) mm.push_back(mm.back() ? 1000u : 0u);
    }
    return scip::mdFrame(stream_echo, static_cast<std::uint32_t>(ms.count()), mm);
}

}  // namespace rbpf::live
