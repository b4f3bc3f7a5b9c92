#include <rbpf/core/Errors.h>
#include <rbpf/live/KobukiPacketParser.h>
#include <rbpf/live/SimulatedKobuki.h>
#include "PseudoTerminal.h"

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstring>
#include <filesystem>
#include <mutex>
#include <thread>

#include <unistd.h>

namespace rbpf::live {

using namespace kobuki;
namespace fs = std::filesystem;

struct SimulatedKobuki::Impl {
    SimulatedKobukiOptions opt;
    mutable std::mutex mutex;
    std::condition_variable wake;
    std::atomic<bool> running{false};
    std::thread thread;

    int master = -1;
    std::string slave;
    PacketParser parser;
    SimulatedBase base;
    std::uint16_t timestamp_ms = 0;
    // The base moves, and its ms counter runs, in real time (from `epoch`), as a real one does
    // also while the host is too busy to read it.
    std::chrono::steady_clock::time_point epoch, last_step, last_flush;
    Bytes held;  // feedback not yet written (opt.batch_s)
    std::uint64_t held_packets = 0;
    std::uint8_t gyro_frame = 0;
    bool answer_versions = false, answer_gains = false;
    Bytes garbage;
    unsigned corrupt = 0;
    std::uint8_t bumper = 0, cliff = 0, wheel_drop = 0;
    std::uint8_t contact_bumper = 0;  // pressed by a wall (opt.collides)
    double battery_v = 16.5;
    SimulatedKobukiStats stats;

    void openPty();   // under mutex
    void closePty();  // under mutex
    void tick();      // under mutex
    /// Steps `b` by dt, stopping where it would first overlap a wall (opt.collides).
    void advance(SimulatedBase& b, double dt) const;
    std::uint8_t bumperAgainstWall(const Pose2& pose) const;
    void readCommands();
    Bytes feedbackPayload();
    void run();
};

void SimulatedKobuki::Impl::openPty() {
    master = detail::openRawPty("simulated kobuki", slave);
    parser.clear();
    if (opt.link_path.empty()) return;
    const std::string error = detail::replaceSymlink(opt.link_path, slave);
    if (!error.empty()) {
        closePty();
        throw IoError::at(opt.link_path, 0, "simulated kobuki: cannot create link: " + error);
    }
}

void SimulatedKobuki::Impl::closePty() {
    if (!opt.link_path.empty()) {
        std::error_code ec;
        fs::remove(opt.link_path, ec);
    }
    if (master >= 0) ::close(master);
    master = -1;
    held.clear();
    held_packets = 0;
}

void SimulatedKobuki::Impl::readCommands() {
    std::uint8_t buf[512];
    while (master >= 0) {
        const ssize_t n = ::read(master, buf, sizeof buf);
        if (n <= 0) break;  // EAGAIN: nothing more; EIO: no slave open
        parser.feed(buf, static_cast<std::size_t>(n),
                    [this](const std::uint8_t* p, std::size_t len) {
                        Commands cmd;
                        if (!decodeCommands(p, len, cmd)) {
                            ++stats.malformed_received;
                            return;
                        }
                        ++stats.command_packets;
                        if (cmd.base_control) {
                            base.setCommand(*cmd.base_control);
                            ++stats.base_controls;
                        }
                        if (cmd.request_extra) {
                            ++stats.request_extras;
                            answer_versions = true;
                        }
                        if (cmd.get_controller_gain) answer_gains = true;
                        if (cmd.set_controller_gain) opt.gains = *cmd.set_controller_gain;
                    });
    }
    stats.bad_checksums_received = parser.stats().bad_checksums;
}

Bytes SimulatedKobuki::Impl::feedbackPayload() {
    BasicSensorData b;
    b.timestamp_ms = timestamp_ms;
    b.bumper = bumper | contact_bumper;
    b.wheel_drop = wheel_drop;
    b.cliff = cliff;
    b.left_encoder = base.leftEncoder();
    b.right_encoder = base.rightEncoder();
    b.battery_dv = static_cast<std::uint8_t>(std::clamp(std::lround(battery_v * 10.0), 0L, 255L));
    Inertia in;
    in.angle_cdeg = base.gyroAngleCdeg();
    in.angle_rate_cdeg = base.gyroRateCdeg();

    Bytes p;
    auto add = [&p](const Bytes& s) { p.insert(p.end(), s.begin(), s.end()); };
    add(encodeBasicSensorData(b));
    add(encodeInertia(in));
    add(encodeDockingIr(DockingIr{}));
    add(encodeCliffPsd(CliffPsd{2000, 2000, 2000}));
    add(encodeCurrent(MotorCurrent{}));
    add(encodeGpInput(GpInput{}));
    if (opt.stream_raw_gyro) {
        // Two samples of the yaw rate in raw units (0.00875 deg/s) on the rotated z axis.
        RawGyro g;
        g.frame_id = gyro_frame++;
        const double raw = in.angle_rate_cdeg / 100.0 / 0.00875;
        const auto z = static_cast<std::uint16_t>(
            static_cast<std::int16_t>(std::clamp(std::lround(raw), -32768L, 32767L)));
        g.samples = {{0, 0, z}, {0, 0, z}};
        add(encodeRawGyro(g));
    }
    if (answer_versions) {
        // The driver completes its handshake on ID 19, so 10 and 11 go first.
        add(encodeHardwareVersion(opt.hardware));
        add(encodeFirmwareVersion(opt.firmware));
        add(encodeUniqueDeviceId(opt.udid));
        answer_versions = false;
    }
    if (answer_gains) {
        add(encodeControllerInfo(opt.gains));
        answer_gains = false;
    }
    return p;
}

void SimulatedKobuki::Impl::advance(SimulatedBase& b, double dt) const {
    const SimulatedBase from = b;
    b.step(dt);
    // A base placed in a wall may drive out of it.
    if (!opt.collides || !opt.collides(b.pose()) || opt.collides(from.pose())) return;
    // The free part of one tick's motion is an interval [0, t_contact): bisect for its end, from
    // below, to dt / 4096 (under 2 um at the Kobuki's top speed).
    double lo = 0.0, hi = dt;
    for (int i = 0; i < 12; ++i) {
        const double mid = 0.5 * (lo + hi);
        SimulatedBase probe = from;
        probe.step(mid);
        (opt.collides(probe.pose()) ? hi : lo) = mid;
    }
    b = from;
    b.step(lo);  // the wheels turn until the contact, then stall
}

std::uint8_t SimulatedKobuki::Impl::bumperAgainstWall(const Pose2& pose) const {
    if (!opt.collides) return 0;
    // Nudge the base 1 mm (a bumper's travel) in 24 directions: those that hit a wall span the
    // half-plane facing it, so their mean direction is the wall's bearing.
    double sx = 0.0, sy = 0.0;
    for (int k = 0; k < 24; ++k) {
        const double bearing = k * M_PI / 12 - M_PI;
        const double a = pose.theta + bearing;
        if (opt.collides(
                {pose.x + 0.001 * std::cos(a), pose.y + 0.001 * std::sin(a), pose.theta})) {
            sx += std::cos(bearing);
            sy += std::sin(bearing);
        }
    }
    if (sx == 0.0 && sy == 0.0) return 0;
    const double bearing = std::atan2(sy, sx);
    // The bumper spans the front half: right, centre, left thirds; behind, the base just stalls.
    constexpr double kThird = M_PI / 6;
    if (std::abs(bearing) > M_PI / 2 + 1e-9) return 0;
    return bearing < -kThird ? 0x01 : bearing > kThird ? 0x04 : 0x02;
}

void SimulatedKobuki::Impl::tick() {
    // Move under the command the base had since the last tick, then take the new commands:
    // truePose() already reported that motion, and a command read now applies from now on.
    const auto now = std::chrono::steady_clock::now();
    advance(base, std::chrono::duration<double>(now - last_step).count());
    contact_bumper = bumperAgainstWall(base.pose());
    last_step = now;
    readCommands();
    const auto ms = std::chrono::duration_cast<std::chrono::milliseconds>(now - epoch).count();
    timestamp_ms = static_cast<std::uint16_t>(opt.initial_timestamp_ms + ms);
    ++stats.ticks;
    if (master < 0) return;
    held.insert(held.end(), garbage.begin(), garbage.end());
    garbage.clear();
    Bytes packet = frame(feedbackPayload());
    if (corrupt > 0) {
        packet.back() ^= 0x5A;
        --corrupt;
    }
    held.insert(held.end(), packet.begin(), packet.end());
    ++held_packets;
    if (opt.batch_s > 0 && std::chrono::duration<double>(now - last_flush).count() < opt.batch_s)
        return;
    last_flush = now;
    // One write per flush; if nobody reads the slave the bytes are dropped, like a real link.
    if (::write(master, held.data(), held.size()) == static_cast<ssize_t>(held.size()))
        stats.packets_sent += held_packets;
    held.clear();
    held_packets = 0;
}

void SimulatedKobuki::Impl::run() {
    const auto period = std::chrono::duration_cast<std::chrono::steady_clock::duration>(
        std::chrono::duration<double>(opt.period_s));
    auto next = std::chrono::steady_clock::now();
    std::unique_lock<std::mutex> lock(mutex);
    last_step = last_flush = next;
    while (running) {
        next += period;
        const auto now = std::chrono::steady_clock::now();
        if (now > next + 5 * period) next = now;  // fell far behind (machine busy): resync
        wake.wait_until(lock, next, [this] { return !running; });
        if (!running) break;
        tick();
    }
}

SimulatedKobuki::SimulatedKobuki(SimulatedKobukiOptions options) : impl_(std::make_unique<Impl>()) {
    if (!(options.period_s > 0)) throw ConfigError("simulated_kobuki.period_s: must be > 0");
    if (!(options.batch_s >= 0)) throw ConfigError("simulated_kobuki.batch_s: must be >= 0");
    impl_->opt = std::move(options);
    impl_->base.setEncoders(impl_->opt.initial_left_ticks, impl_->opt.initial_right_ticks);
    impl_->timestamp_ms = impl_->opt.initial_timestamp_ms;
    impl_->epoch = impl_->last_step = impl_->last_flush = std::chrono::steady_clock::now();
    impl_->battery_v = impl_->opt.battery_v;
}

SimulatedKobuki::~SimulatedKobuki() {
    stop();
    std::lock_guard<std::mutex> lock(impl_->mutex);
    impl_->closePty();
}

void SimulatedKobuki::start() {
    if (impl_->running) return;
    {
        std::lock_guard<std::mutex> lock(impl_->mutex);
        if (impl_->master < 0) impl_->openPty();
    }
    impl_->running = true;
    impl_->thread = std::thread([this] { impl_->run(); });
}

void SimulatedKobuki::stop() {
    if (!impl_->thread.joinable()) return;
    {
        std::lock_guard<std::mutex> lock(impl_->mutex);
        impl_->running = false;
        impl_->wake.notify_all();
    }
    impl_->thread.join();
}

std::string SimulatedKobuki::devicePath() const {
    std::lock_guard<std::mutex> lock(impl_->mutex);
    return impl_->opt.link_path.empty() ? impl_->slave : impl_->opt.link_path;
}

std::string SimulatedKobuki::slavePath() const {
    std::lock_guard<std::mutex> lock(impl_->mutex);
    return impl_->slave;
}

void SimulatedKobuki::closeDevice() {
    std::lock_guard<std::mutex> lock(impl_->mutex);
    impl_->closePty();
}

void SimulatedKobuki::openDevice() {
    std::lock_guard<std::mutex> lock(impl_->mutex);
    if (impl_->master < 0) impl_->openPty();
}

bool SimulatedKobuki::deviceOpen() const {
    std::lock_guard<std::mutex> lock(impl_->mutex);
    return impl_->master >= 0;
}

void SimulatedKobuki::injectGarbage(const Bytes& bytes) {
    std::lock_guard<std::mutex> lock(impl_->mutex);
    impl_->garbage.insert(impl_->garbage.end(), bytes.begin(), bytes.end());
}

void SimulatedKobuki::corruptNextPackets(unsigned n) {
    std::lock_guard<std::mutex> lock(impl_->mutex);
    impl_->corrupt += n;
}

void SimulatedKobuki::setBumper(std::uint8_t flags) {
    std::lock_guard<std::mutex> lock(impl_->mutex);
    impl_->bumper = flags;
}
void SimulatedKobuki::setCliff(std::uint8_t flags) {
    std::lock_guard<std::mutex> lock(impl_->mutex);
    impl_->cliff = flags;
}
void SimulatedKobuki::setWheelDrop(std::uint8_t flags) {
    std::lock_guard<std::mutex> lock(impl_->mutex);
    impl_->wheel_drop = flags;
}
void SimulatedKobuki::setBatteryVoltage(double volts) {
    std::lock_guard<std::mutex> lock(impl_->mutex);
    impl_->battery_v = volts;
}

Pose2 SimulatedKobuki::truePose() const {
    std::lock_guard<std::mutex> lock(impl_->mutex);
    if (!impl_->running) return impl_->base.pose();
    // Where the base is now, not at the last tick: the lidar casts from here.
    SimulatedBase now = impl_->base;
    impl_->advance(
        now,
        std::chrono::duration<double>(std::chrono::steady_clock::now() - impl_->last_step).count());
    return now.pose();
}

BaseControl SimulatedKobuki::lastCommand() const {
    std::lock_guard<std::mutex> lock(impl_->mutex);
    return impl_->base.command();
}

SimulatedKobukiStats SimulatedKobuki::stats() const {
    std::lock_guard<std::mutex> lock(impl_->mutex);
    return impl_->stats;
}

void SimulatedKobuki::withBase(const std::function<void(kobuki::SimulatedBase&)>& fn) {
    std::lock_guard<std::mutex> lock(impl_->mutex);
    fn(impl_->base);
}

}  // namespace rbpf::live
