#include <rbpf/core/Errors.h>
#include <rbpf/live/LiveSession.h>
#include <rbpf/live/SimulatedRobot.h>
#include <rbpf/live/WaypointPilot.h>

#include <mrpt/core/Clock.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <mutex>
#include <sstream>
#include <thread>

namespace rbpf::live {

namespace {

// What a Runner owns: forwards to the session's LiveSource and keeps the session alive.
class SessionSource : public io::Source {
   public:
    SessionSource(std::shared_ptr<LiveSession> session, LiveSource& source)
        : session_(std::move(session)), source_(source) {}
    std::optional<io::Step> next() override { return source_.next(); }
    double progress() const override { return -1.0; }
    std::string name() const override { return source_.name(); }

   private:
    std::shared_ptr<LiveSession> session_;
    LiveSource& source_;
};

}  // namespace

struct LiveSession::Impl {
    mutable std::mutex mutex;
    std::unique_ptr<WaypointPilot> pilot;  // under mutex
    bool source_taken = false;
    std::atomic<bool> shut{false};
    // Simulated ground truth, sampled by `sampler` every 10 ms.
    std::vector<TimedPose> truth;  // under mutex
    std::thread sampler;
};

LiveSession::LiveSession(LiveConfig config, std::string rawlog_path)
    : config_(std::move(config)),
      rawlog_path_(std::move(rawlog_path)),
      impl_(std::make_unique<Impl>()) {}

std::shared_ptr<LiveSession> LiveSession::start(LiveConfig config, const std::string& rawlog_path,
                                                const std::function<bool()>& cancelled) {
    std::shared_ptr<LiveSession> s(new LiveSession(std::move(config), rawlog_path));
    s->connect(cancelled ? cancelled : [] { return false; });
    return s;
}

void LiveSession::connect(const std::function<bool()>& cancelled) {
    LiveConfig& c = config_;
    if (c.simulated) {
        sim_ = std::make_unique<SimulatedRobot>(c.simulation);
        sim_->start();
        c.kobuki.port = sim_->kobukiPort();
        c.lidar.driver = "hokuyo";
        c.lidar.port = sim_->lidarAddress();
        c.lidar.pose = c.simulation.lidar_mount;
    }
    // The dead-man lives in the driver, next to the hardware: a command not renewed within
    // deadman_s is replaced by a stop. The pilot renews at 50 Hz.
    if (c.kobuki.command_timeout_s <= 0) c.kobuki.command_timeout_s = c.teleop.deadman_s;
    base_ = std::make_unique<KobukiDriver>(c.kobuki);
    lidar_ = std::make_unique<LidarDevice>(c.lidar);
    base_->start();
    lidar_->start();

    std::ostringstream timeout;
    timeout << c.connect_timeout_s;
    const auto waitFor = [&](const auto& device, const auto& pred) {
        const auto end =
            std::chrono::steady_clock::now() + std::chrono::duration<double>(c.connect_timeout_s);
        while (std::chrono::steady_clock::now() < end) {
            if (cancelled()) return false;
            if (device.waitUntil(pred, 0.05)) return true;
        }
        return false;
    };
    const auto why = [&](const std::string& last_error) {
        return cancelled() ? std::string("cancelled")
                           : "no data within " + timeout.str() + " s" +
                                 (last_error.empty() ? "" : ": ") + last_error;
    };
    if (!waitFor(*base_,
                 [](const KobukiDriverStatus& s) { return s.link == LinkStatus::Connected; })) {
        const std::string e = base_->status().last_error;
        shutdown();
        throw IoError("kobuki: cannot open " + c.kobuki.port + " (handshake: " + why(e) + ")");
    }
    if (!waitFor(*lidar_, [](const LidarDeviceStatus& s) { return s.scans > 0; })) {
        const std::string e = lidar_->status().last_error;
        shutdown();
        throw IoError("lidar: cannot open " + c.lidar.port + " (" + c.lidar.driver + ", " + why(e) +
                      ")");
    }
    // The session starts now, or once the scans carry the time they were made (CHokuyoURG:
    // a second later); a lidar that never settles is still used.
    lidar_->waitUntil([](const LidarDeviceStatus& s) { return s.stamps_settled; }, 2.0);
    lidar_->takeScans();

    LiveSourceOptions options;
    options.source = c.map.source;
    options.rawlog_path = rawlog_path_;
    source_ = std::make_unique<LiveSource>(*base_, *lidar_, options);
    source_->start();

    if (sim_) {
        impl_->sampler = std::thread([this] {
            const Pose2 origin = sim_->startPose();
            while (!impl_->shut) {
                {
                    std::lock_guard<std::mutex> lock(impl_->mutex);
                    impl_->truth.push_back(
                        {mrpt::Clock::nowDouble(), sim_->truePose().ominus(origin)});
                }
                std::this_thread::sleep_for(std::chrono::milliseconds(10));
            }
        });
    }
}

LiveSession::~LiveSession() { shutdown(); }

std::unique_ptr<io::Source> LiveSession::stepSource() {
    std::lock_guard<std::mutex> lock(impl_->mutex);
    if (impl_->source_taken) throw std::logic_error("LiveSession::stepSource called twice");
    impl_->source_taken = true;
    return std::make_unique<SessionSource>(shared_from_this(), *source_);
}

void LiveSession::startTour() {
    if (!sim_) throw ConfigError("live: the scripted tour needs the simulated robot");
    std::lock_guard<std::mutex> lock(impl_->mutex);
    if (impl_->pilot) return;
    WaypointPilotParams pp;
    pp.speed = config_.simulation.speed;
    pp.turn_rate = config_.simulation.turn_rate;
    pp.laps = config_.simulation.laps;
    impl_->pilot = std::make_unique<WaypointPilot>(*base_, sim_->waypoints(), sim_->truePose(), pp);
    impl_->pilot->start();
}

bool LiveSession::tourFinished() const {
    std::lock_guard<std::mutex> lock(impl_->mutex);
    return impl_->pilot && impl_->pilot->finished();
}

std::size_t LiveSession::waypointsReached() const {
    std::lock_guard<std::mutex> lock(impl_->mutex);
    return impl_->pilot ? impl_->pilot->reached() : 0;
}

void LiveSession::teleop(double v, double w) {
    {
        // The user has taken over: the tour stops (and keeps its figures).
        std::lock_guard<std::mutex> lock(impl_->mutex);
        if (impl_->pilot) impl_->pilot->stop();
    }
    const TeleopLimits& t = config_.teleop;
    base_->setVelocity(std::clamp(v, -t.max_linear, t.max_linear),
                       std::clamp(w, -t.max_angular, t.max_angular));
}

void LiveSession::stopBase() { base_->stopMotion(); }

void LiveSession::requestStop() {
    if (source_) source_->requestStop();
}

bool LiveSession::stopRequested() const { return source_ && source_->stopRequested(); }

LiveSourceStats LiveSession::sourceStats() const {
    return source_ ? source_->stats() : LiveSourceStats{};
}

std::vector<TimedPose> LiveSession::groundTruth() const {
    std::lock_guard<std::mutex> lock(impl_->mutex);
    return impl_->truth;
}

void LiveSession::shutdown() {
    if (impl_->shut.exchange(true)) return;
    if (impl_->sampler.joinable()) impl_->sampler.join();
    {
        std::lock_guard<std::mutex> lock(impl_->mutex);
        if (impl_->pilot) impl_->pilot->stop();
    }
    if (source_) source_->requestStop();
    if (lidar_) lidar_->stop();
    if (base_) base_->stop();
    if (sim_) sim_->stop();
}

Pose2 poseAt(const std::vector<TimedPose>& track, double t) {
    if (track.empty()) return Pose2{};
    auto it = std::lower_bound(track.begin(), track.end(), t,
                               [](const TimedPose& p, double x) { return p.t < x; });
    if (it == track.begin()) return it->pose;
    if (it == track.end()) return track.back().pose;
    const auto& a = *(it - 1);
    const double span = it->t - a.t;
    return interpolate(a.pose, it->pose, span > 0 ? (t - a.t) / span : 0.0);
}

}  // namespace rbpf::live
