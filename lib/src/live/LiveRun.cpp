#include <rbpf/core/Errors.h>
#include <rbpf/live/LiveRun.h>
#include <rbpf/live/LiveSession.h>
#include <rbpf/live/SimulatedRobot.h>
#include <rbpf/plugin/FilterRegistry.h>
#include <rbpf/run/MapOutputs.h>

#include <mrpt/core/Clock.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <numeric>
#include <sstream>

namespace rbpf::live {

void LiveTimings::onStep(const run::RunRecord& record, const filter::StepStats& stats) {
    if (record.online.empty()) return;
    all_s_.push_back(mrpt::Clock::nowDouble() - record.online.back().t);
    if (!(stats.flags & filter::StepStats::kSkipped)) updates_s_.push_back(all_s_.back());
}

double percentile(std::vector<double> v, double q) {
    if (v.empty()) return 0.0;
    std::sort(v.begin(), v.end());
    return v[static_cast<std::size_t>(q * static_cast<double>(v.size() - 1) + 0.5)];
}

namespace {

struct LiveJsonInputs {
    const run::Session* run = nullptr;
    const LiveTimings* timings = nullptr;
    double drop_at = 0.0;
};

std::string liveJson(LiveSession& session, const LiveJsonInputs& in, const LiveFigures& f,
                     double data_s, double engine_s) {
    const LiveConfig& config = session.config();
    const auto ss = session.sourceStats();
    const auto ls = session.lidar().status();
    const auto ks = session.base().status();
    const auto& all = in.timings->all();
    const auto& updates = in.timings->updates();

    using Json = nlohmann::ordered_json;
    Json j;
    j["mode"] = config.simulated ? "simulated" : "hardware";
    j["stop_reason"] = in.run->stopReason();
    j["filter"] = in.run->config().filter;
    j["particles"] = in.run->config().particles;
    j["session_seconds"] = in.run->elapsedSeconds();
    j["data_seconds"] = data_s;
    j["engine_seconds"] = engine_s;
    j["real_time_factor"] = f.real_time_factor;
    j["scans_received"] = ss.scans_received;
    j["steps_produced"] = ss.steps_produced;
    j["steps_recorded"] = ss.steps_recorded;
    j["steps_processed"] = f.steps;
    j["steps_without_odometry"] = ss.steps_without_odometry;
    j["odometry_samples"] = ss.odometry_samples;
    j["latency_ms"] = {{"mean", f.latency_mean_ms},
                       {"p50", 1000.0 * percentile(all, 0.5)},
                       {"p95", f.latency_p95_ms},
                       {"max", 1000.0 * percentile(all, 1.0)}};
    j["map_update_latency_ms"] = {{"updates", f.map_updates},
                                  {"p50", 1000.0 * percentile(updates, 0.5)},
                                  {"p95", f.update_p95_ms},
                                  {"max", 1000.0 * percentile(updates, 1.0)}};
    j["lidar"] = {{"driver", config.lidar.mrptClass()},
                  {"port", config.lidar.port},
                  {"lost", ls.lost_count},
                  {"reconnects", ls.reconnects},
                  {"last_error", ls.last_error}};
    j["kobuki"] = {{"port", config.kobuki.port},
                   {"packets", ks.packets},
                   {"lost", ks.lost_count},
                   {"reconnects", ks.reconnects},
                   {"last_error", ks.last_error}};
    if (SimulatedRobot* sim = session.simulator()) {
        const Pose2 s0 = sim->startPose();
        // lidar_frames_sent includes the frames before the session started and any in flight
        // at a cable pull.
        j["simulation"] = {{"world", config.simulation.world},
                           {"world_seed", config.simulation.world_seed},
                           {"start_pose", {s0.x, s0.y, s0.theta}},
                           {"waypoints_reached", session.waypointsReached()},
                           {"tour_complete", session.tourFinished()},
                           {"drop_at", in.drop_at},
                           {"lidar_frames_sent", sim->lidar().stats().frames},
                           {"lidar_connections", sim->lidar().stats().connections}};
    }
    return j.dump(2) + "\n";
}

}  // namespace

LiveRun::LiveRun(std::shared_ptr<LiveSession> session, LiveRunOptions options)
    : session_(std::move(session)), options_(std::move(options)) {
    watcher_ = std::thread([this] { watch(); });
}

LiveRun::~LiveRun() { sourceEnded(); }

void LiveRun::watch() {
    // Ends the session (Ctrl-C, duration, end of the tour) and pulls the cables for drop_at.
    const auto t0 = std::chrono::steady_clock::now();
    SimulatedRobot* sim = session_->simulator();
    const double drop_at = options_.drop_at;
    bool dropped = false, replugged = false;
    while (!done_) {
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
        const double el =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        if (sim && drop_at > 0 && !dropped && el >= drop_at) {
            sim->lidar().dropConnection();
            sim->kobuki().closeDevice();
            dropped = true;
        }
        if (dropped && !replugged && el >= drop_at + 1.0) {
            sim->kobuki().openDevice();
            replugged = true;
        }
        if (session_->stopRequested()) continue;
        std::string reason;
        if (options_.interrupted && options_.interrupted())
            reason = "interrupted";
        else if (session_->config().duration_s > 0 && el >= session_->config().duration_s)
            reason = "duration";
        else if (session_->tourFinished())
            reason = "tour complete";
        else
            continue;
        {
            std::lock_guard<std::mutex> lock(mutex_);
            reason_ = reason;
        }
        session_->requestStop();
    }
}

void LiveRun::stopSource() { session_->requestStop(); }

std::string LiveRun::stopReason() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return reason_;
}

void LiveRun::onStep(const run::RunRecord& record, const filter::StepStats& stats) {
    timings_.onStep(record, stats);
}

void LiveRun::sourceEnded() {
    // The watcher stops, then the devices (both idempotent: the destructor calls this too).
    done_ = true;
    if (watcher_.joinable()) watcher_.join();
    session_->shutdown();
}

void LiveRun::finish(const std::string& dir, const run::Session& run) {
    const run::RunRecord& rec = run.record();
    const std::filesystem::path out(dir);
    double engine_s = 0.0;
    for (const auto& s : rec.steps) engine_s += s.ms / 1000.0;
    const double data_s = rec.online.back().t - rec.online.front().t;
    const auto& all = timings_.all();
    LiveFigures f;
    f.steps = rec.steps.size();
    f.real_time_factor = engine_s > 0 ? data_s / engine_s : 0.0;
    f.latency_mean_ms = all.empty() ? 0.0
                                    : 1000.0 * std::accumulate(all.begin(), all.end(), 0.0) /
                                          static_cast<double>(all.size());
    f.latency_p95_ms = 1000.0 * percentile(all, 0.95);
    f.map_updates = timings_.updates().size();
    f.update_p95_ms = 1000.0 * percentile(timings_.updates(), 0.95);
    LiveJsonInputs in;
    in.run = &run;
    in.timings = &timings_;
    in.drop_at = options_.drop_at;
    run::writeTextFile((out / "live.json").string(), liveJson(*session_, in, f, data_s, engine_s));
    figures_ = f;

    if (session_->simulator()) {
        // Ground truth in the odometry frame (the start pose is its origin), at each step time.
        const std::vector<TimedPose> truth = session_->groundTruth();
        std::ostringstream gt;
        gt << std::fixed;
        gt.precision(6);
        for (const auto& p : rec.online) {
            const Pose2 g = poseAt(truth, p.t);
            gt << p.t << ' ' << g.x << ' ' << g.y << ' ' << g.theta << '\n';
        }
        run::writeTextFile((out / "ground-truth.txt").string(), gt.str());
    }
}

std::unique_ptr<run::Session> startLiveRun(const LiveConfig& config, const std::string& out_dir,
                                           std::shared_ptr<const plugin::FilterRegistry> registry,
                                           const run::SessionOptions& session_options,
                                           LiveRunOptions options) {
    // A bad filter name or parameter is reported before any device is started.
    config.map.resolveParams(registry->filterParams(config.map.filter));
    std::error_code ec;
    std::filesystem::create_directories(out_dir, ec);
    if (ec || !std::filesystem::is_directory(out_dir))
        throw IoError(out_dir + ": cannot create output folder" + (ec ? ": " + ec.message() : ""));
    const std::string rawlog = (std::filesystem::path(out_dir) / "live.rawlog").string();
    auto session = LiveSession::start(config, rawlog, options.interrupted);
    auto steps = session->stepSource();
    auto run = std::make_unique<run::Session>(std::move(steps), rawlog, config.map,
                                              std::move(registry), session_options,
                                              std::make_unique<LiveRun>(session, options));
    if (session->simulator()) session->startTour();
    return run;
}

}  // namespace rbpf::live
