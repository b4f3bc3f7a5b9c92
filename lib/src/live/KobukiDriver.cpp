#include <rbpf/core/Errors.h>
#include <rbpf/live/DeviceClock.h>
#include <rbpf/live/EncoderOdometry.h>
#include <rbpf/live/KobukiDriver.h>
#include <rbpf/live/KobukiKinematics.h>
#include <rbpf/live/KobukiPacketParser.h>
#include <rbpf/live/SerialPort.h>

#include <mrpt/core/Clock.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <deque>
#include <mutex>
#include <thread>

namespace rbpf::live {

using namespace kobuki;
using Clock = std::chrono::steady_clock;

namespace {

// The most a wheel can have travelled during an outage of `down`: a Kobuki wheel does not
// exceed 0.7 m/s (1 m/s with margin), plus 5 cm; never more than 2.5 m, since 16-bit counters
// are ambiguous beyond 32768 ticks (2.8 m).
double resumeLimit(Clock::duration down) {
    const double s = std::chrono::duration<double>(down).count();
    return std::min(2.5, 1.0 * s + 0.05);
}

}  // namespace

const char* toString(LinkStatus s) {
    switch (s) {
        case LinkStatus::Stopped:
            return "stopped";
        case LinkStatus::Connecting:
            return "connecting";
        case LinkStatus::Connected:
            return "connected";
        case LinkStatus::Lost:
            return "lost";
        case LinkStatus::Reconnecting:
            return "reconnecting";
        case LinkStatus::Incompatible:
            return "incompatible";
    }
    return "?";
}

struct KobukiDriver::Impl {
    KobukiDriverParams params;

    mutable std::mutex mutex;
    mutable std::condition_variable changed;
    KobukiDriverStatus st;
    std::deque<OdometrySample> samples;
    std::optional<OdometrySample> newest;
    BaseControl requested;
    Clock::time_point requested_at = Clock::now();
    bool reset_requested = false;

    std::atomic<bool> running{false};
    std::thread thread;

    // Thread-only state.
    SerialPort port;
    PacketParser parser;
    EncoderOdometry odometry;
    // Readings are stamped by the base's u16 ms counter, mapped to the host clock.
    DeviceClock firmware_clock{DeviceClockParams{65.536}};
    Pose2 fused;
    bool gyro_seeded = false;
    double gyro_offset = 0.0;
    std::optional<Version> pending_hw, pending_fw;
    bool ever_connected = false;
    bool handshake_done = false;
    Clock::time_point last_packet;
    bool resume_pending = false;        // the first reading after a reconnect is not in yet
    Clock::time_point link_down_since;  // last valid packet before the link went down

    void run();
    bool tryOpen();
    void readOnce();
    void markLost(const std::string& why);
    void onPayload(const std::uint8_t* payload, std::size_t n);
    void sendAfterPacket();
    BaseControl filteredCommand();  // under mutex
    void updateParserStats() {
        const auto& p = parser.stats();
        st.bad_checksums = p.bad_checksums;
        st.discarded_bytes = p.discarded_bytes;
        malformedFromParser = p.malformed;
        st.malformed = malformedFromParser + malformedPayloads;
    }
    std::uint64_t malformedFromParser = 0, malformedPayloads = 0;

    void setLink(LinkStatus s) {
        st.link = s;
        changed.notify_all();
    }
    // Sleeps up to `s` seconds, waking early on stop().
    void pause(double s) {
        std::unique_lock<std::mutex> lock(mutex);
        changed.wait_for(lock, std::chrono::duration<double>(s), [this] { return !running; });
    }
};

KobukiDriver::KobukiDriver(KobukiDriverParams params) : impl_(std::make_unique<Impl>()) {
    params.validate();
    impl_->params = std::move(params);
}

KobukiDriver::~KobukiDriver() { stop(); }

void KobukiDriver::start() {
    if (impl_->running) return;
    impl_->running = true;
    {
        std::lock_guard<std::mutex> lock(impl_->mutex);
        impl_->setLink(LinkStatus::Connecting);
    }
    impl_->thread = std::thread([this] { impl_->run(); });
}

void KobukiDriver::stop() {
    if (!impl_->thread.joinable()) return;
    {
        std::lock_guard<std::mutex> lock(impl_->mutex);
        impl_->running = false;
        impl_->changed.notify_all();
    }
    impl_->thread.join();
    std::lock_guard<std::mutex> lock(impl_->mutex);
    impl_->setLink(LinkStatus::Stopped);
}

void KobukiDriver::setBaseControl(const BaseControl& c) {
    std::lock_guard<std::mutex> lock(impl_->mutex);
    impl_->requested = c;
    impl_->requested_at = Clock::now();
}

void KobukiDriver::setVelocity(double v, double w) {
    setBaseControl(baseControlFromVelocity(v, w));
}

void KobukiDriver::resetOdometry() {
    std::lock_guard<std::mutex> lock(impl_->mutex);
    impl_->reset_requested = true;
}

KobukiDriverStatus KobukiDriver::status() const {
    std::lock_guard<std::mutex> lock(impl_->mutex);
    return impl_->st;
}

std::vector<OdometrySample> KobukiDriver::takeSamples() {
    std::lock_guard<std::mutex> lock(impl_->mutex);
    std::vector<OdometrySample> out(impl_->samples.begin(), impl_->samples.end());
    impl_->samples.clear();
    return out;
}

std::optional<OdometrySample> KobukiDriver::latest() const {
    std::lock_guard<std::mutex> lock(impl_->mutex);
    return impl_->newest;
}

bool KobukiDriver::waitUntil(const std::function<bool(const KobukiDriverStatus&)>& pred,
                             double timeout_s) const {
    std::unique_lock<std::mutex> lock(impl_->mutex);
    return impl_->changed.wait_for(lock, std::chrono::duration<double>(timeout_s),
                                   [&] { return pred(impl_->st); });
}

// ---- the thread -------------------------------------------------------------------------

void KobukiDriver::Impl::run() {
    while (running) {
        try {
            if (!port.isOpen()) {
                if (!tryOpen()) {
                    pause(params.reconnect_period_s);
                    continue;
                }
            }
            readOnce();
        } catch (const std::exception& e) {
            markLost(e.what());
        } catch (...) {
            markLost("unknown error");
        }
    }
    // Leave the base stopped when we let go of it.
    if (port.isOpen()) {
        try {
            const Bytes stop_frame = frame(encodeBaseControl(BaseControl{}));
            port.write(stop_frame.data(), stop_frame.size(), 50);
        } catch (...) {
        }
        port.close();
    }
}

bool KobukiDriver::Impl::tryOpen() {
    try {
        port.open(params.port, 115200);
    } catch (const std::exception& e) {
        std::lock_guard<std::mutex> lock(mutex);
        st.last_error = e.what();
        setLink(ever_connected ? LinkStatus::Reconnecting : LinkStatus::Connecting);
        return false;
    }
    parser.clear();
    firmware_clock.reset();  // the base may have rebooted
    // Continue the pose across a reconnect: the first reading decides (onPayload) whether the
    // encoders carry on from the last one or seed again.
    if (ever_connected && !resume_pending) {
        resume_pending = true;
        link_down_since = last_packet;
    }
    pending_hw.reset();
    pending_fw.reset();
    handshake_done = false;
    last_packet = Clock::now();
    std::lock_guard<std::mutex> lock(mutex);
    st.version.reset();
    st.gains.reset();
    setLink(ever_connected ? LinkStatus::Reconnecting : LinkStatus::Connecting);
    return true;
}

void KobukiDriver::Impl::markLost(const std::string& why) {
    port.close();
    {
        std::lock_guard<std::mutex> lock(mutex);
        st.last_error = why;
        ++st.lost_count;
        setLink(LinkStatus::Lost);
    }
    pause(params.reconnect_period_s);
}

void KobukiDriver::Impl::readOnce() {
    std::uint8_t buf[512];
    const std::size_t n = port.read(buf, sizeof buf, 20);
    if (n > 0) {
        parser.feed(buf, n, [this](const std::uint8_t* p, std::size_t len) { onPayload(p, len); });
        std::lock_guard<std::mutex> lock(mutex);
        updateParserStats();
        changed.notify_all();
    }
    const double silent = std::chrono::duration<double>(Clock::now() - last_packet).count();
    if (silent > params.lost_timeout_s)
        throw IoError::at(params.port, 0, "no valid packet for " + std::to_string(silent) + " s");
}

void KobukiDriver::Impl::onPayload(const std::uint8_t* payload, std::size_t n) {
    Feedback fb;
    std::string error;
    const bool ok = decodeFeedback(payload, n, fb, &error);
    const double host_t = mrpt::Clock::nowDouble();
    std::unique_lock<std::mutex> lock(mutex);
    if (!ok) {
        ++malformedPayloads;
        st.last_error = "malformed payload: " + error;
        return;  // a frame that passed the checksum but does not parse is not used
    }
    last_packet = Clock::now();
    ++st.packets;

    if (reset_requested) {
        reset_requested = false;
        odometry.setPose(Pose2{});
        fused = Pose2{};
        gyro_seeded = false;
    }

    // Handshake: HW and FW versions come first, the UDID completes it (HARDWARE.md 1.4).
    if (fb.hardware_version) pending_hw = fb.hardware_version;
    if (fb.firmware_version) pending_fw = fb.firmware_version;
    if (fb.controller_info) st.gains = fb.controller_info;
    if (fb.udid && pending_hw && pending_fw) {
        VersionInfo vi;
        vi.hardware = *pending_hw;
        vi.firmware = *pending_fw;
        vi.udid = *fb.udid;
        vi.firmware_supported = vi.firmware.major == 1;
        vi.firmware_recommended = vi.firmware.code() == 0x010104 || vi.firmware.code() == 0x010200;
        st.version = vi;
        if (!handshake_done) {
            handshake_done = true;
            if (ever_connected) ++st.reconnects;
            ever_connected = true;
        }
        setLink(vi.firmware_supported ? LinkStatus::Connected : LinkStatus::Incompatible);
    }

    if (fb.basic) {
        const BasicSensorData& b = *fb.basic;
        // Safety flags: bumper and cliff stop forward motion, a wheel drop stops all motion.
        st.safety.bumper = b.bumper;
        st.safety.cliff = b.cliff;
        st.safety.wheel_drop = b.wheel_drop;
        st.safety.forward_blocked = b.bumper != 0 || b.cliff != 0;
        st.safety.motion_blocked = b.wheel_drop != 0 || st.link == LinkStatus::Incompatible;

        BatteryState& bat = st.battery;
        bat.voltage = b.battery_dv / 10.0;
        const double range = params.battery_capacity_v - params.battery_dangerous_v;
        bat.percent =
            std::clamp((bat.voltage - params.battery_dangerous_v) / range * 100.0, 0.0, 100.0);
        bat.level = bat.voltage <= params.battery_dangerous_v ? BatteryLevel::Dangerous
                    : bat.voltage <= params.battery_low_v     ? BatteryLevel::Low
                                                              : BatteryLevel::Healthy;
        bat.charging = (b.charger & 0x0F) == 6;
        bat.charged = (b.charger & 0x0F) == 2;
        bat.on_adapter = (b.charger & 0x10) != 0;

        const bool resuming = resume_pending;
        if (resuming) {
            resume_pending = false;
            odometry.resume(resumeLimit(Clock::now() - link_down_since));
        }
        const Pose2 inc = odometry.update(b.left_encoder, b.right_encoder, b.timestamp_ms);
        // A base that was reset while away has a new gyro origin too.
        if (resuming && !odometry.lastUpdateResumed()) gyro_seeded = false;
        // Pose composition with the encoder increment (HARDWARE.md 1.5); with the gyro the
        // heading is then overwritten by the gyro's.
        fused = fused.oplus(inc);
        OdometrySample s;
        s.t = firmware_clock.toHost(b.timestamp_ms / 1000.0, host_t);
        s.firmware_ms = b.timestamp_ms;
        s.encoder_pose = odometry.pose();
        s.v = odometry.v();
        s.w = odometry.w();
        s.left_ticks = b.left_encoder;
        s.right_ticks = b.right_encoder;
        if (params.use_gyro_heading && fb.inertia) {
            const double raw = fb.inertia->angleRad();
            if (!gyro_seeded) {
                // Offset from the first reading, chosen so the heading carries on without a jump.
                gyro_offset = wrapAngle(raw - fused.theta);
                gyro_seeded = true;
            }
            fused.theta = wrapAngle(raw - gyro_offset);
            s.w = fb.inertia->rateRadPerSec();
            s.has_gyro = true;
        }
        s.pose = fused;
        samples.push_back(s);
        while (samples.size() > params.max_queued_samples) samples.pop_front();
        newest = s;
    }
    changed.notify_all();
    lock.unlock();
    sendAfterPacket();
}

BaseControl KobukiDriver::Impl::filteredCommand() {
    BaseControl c = requested;
    if (params.command_timeout_s > 0 &&
        std::chrono::duration<double>(Clock::now() - requested_at).count() >
            params.command_timeout_s)
        c = BaseControl{};
    const bool moving = c.speed_mm_s != 0;
    const bool forward = velocityFromBaseControl(c).v > 1e-6;
    if ((st.safety.motion_blocked && moving) || (st.safety.forward_blocked && forward)) {
        ++st.safety.refused_commands;
        c = BaseControl{};
    }
    return c;
}

void KobukiDriver::Impl::sendAfterPacket() {
    // One Base Control per feedback packet; the handshake requests repeat until answered.
    Bytes out;
    bool need_versions = false, need_gains = false;
    {
        std::lock_guard<std::mutex> lock(mutex);
        const BaseControl c = filteredCommand();
        st.last_sent = c;
        out = frame(encodeBaseControl(c));
        need_versions = !handshake_done;
        need_gains = !st.gains.has_value();
    }
    if (need_versions) {
        const Bytes f = frame(encodeRequestExtra(kRequestAllVersionInfo));
        out.insert(out.end(), f.begin(), f.end());
    }
    if (need_gains) {
        const Bytes f = frame(encodeGetControllerGain());
        out.insert(out.end(), f.begin(), f.end());
    }
    port.write(out.data(), out.size(), 100);
}

mrpt::obs::CObservationOdometry::Ptr toObservation(const OdometrySample& s,
                                                   const std::string& sensor_label) {
    auto obs = mrpt::obs::CObservationOdometry::Create();
    obs->timestamp = mrpt::Clock::fromDouble(s.t);
    obs->sensorLabel = sensor_label;
    obs->odometry = mrpt::poses::CPose2D(s.pose.x, s.pose.y, s.pose.theta);
    obs->hasEncodersInfo = true;
    obs->encoderLeftTicks = s.left_ticks;
    obs->encoderRightTicks = s.right_ticks;
    obs->hasVelocities = true;
    obs->velocityLocal = mrpt::math::TTwist2D(s.v, 0.0, s.w);
    return obs;
}

}  // namespace rbpf::live
