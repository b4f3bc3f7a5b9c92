// `rbpf live`: a headless live mapping session. Kobuki + lidar (or the simulated robot) ->
// LiveSource (recording live.rawlog as Steps arrive) -> the same Runner/Engine path and output
// folder as `rbpf map`, plus live.json (session figures) and, when simulated, ground-truth.txt.
#include "Args.h"
#include "Commands.h"
#include "ProgressLine.h"

#include <rbpf/core/Errors.h>
#include <rbpf/export/JsonWriter.h>
#include <rbpf/live/KobukiDriver.h>
#include <rbpf/live/LidarDevice.h>
#include <rbpf/live/LiveConfig.h>
#include <rbpf/live/LiveSource.h>
#include <rbpf/live/SimulatedRobot.h>
#include <rbpf/live/WaypointPilot.h>
#include <rbpf/plugin/FilterRegistry.h>
#include <rbpf/run/MapOutputs.h>
#include <rbpf/run/Report.h>
#include <rbpf/run/ResourceUsage.h>
#include <rbpf/run/Runner.h>

#include <mrpt/core/Clock.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <mutex>
#include <numeric>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace rbpf::cli {

namespace {

constexpr const char* kLiveUsage =
    "usage: rbpf live [CONFIG.yaml] --out DIR [--simulated] [--duration S] [--filter F]\n"
    "                 [--particles N] [--seed S] [--set key=value]... [--plugin-path DIR]...\n"
    "                 [--drop-at S] [--quiet]\n"
    "  --simulated   the simulated robot (lab world, a closed tour); no CONFIG needed\n"
    "  --duration S  stop after S seconds (default: Ctrl-C, or the end of the simulated tour)\n"
    "  --drop-at S   simulated only: pull both cables at S s (TCP drop, pty closed for 1 s)\n";

volatile std::sig_atomic_t g_interrupted = 0;
extern "C" void onInterrupt(int) { g_interrupted = 1; }

live::LiveConfig buildConfig(const Args& args) {
    live::LiveConfig c;
    if (args.positional().size() > 1)
        throw ConfigError(std::string("expected at most one CONFIG.yaml\n") + kLiveUsage);
    if (!args.positional().empty()) c.applyYamlFile(args.positional()[0]);
    if (args.flag("simulated")) c.simulated = true;
    if (args.positional().empty() && !c.simulated)
        throw ConfigError(std::string("expected CONFIG.yaml, or --simulated\n") + kLiveUsage);
    if (const auto d = args.real("duration")) {
        if (*d < 0) throw ConfigError("option --duration: must be >= 0");
        c.duration_s = *d;
    }
    if (const auto f = args.value("filter")) c.map.filter = *f;
    if (const auto n = args.integer("particles")) {
        if (*n < 1) throw ConfigError("option --particles: must be at least 1");
        c.map.particles = static_cast<std::size_t>(*n);
    }
    if (const auto s = args.integer("seed")) {
        if (*s < 0) throw ConfigError("option --seed: must be >= 0");
        c.map.seed = static_cast<std::uint64_t>(*s);
    }
    for (const auto& kv : args.values("set")) c.map.applySet(kv);
    return c;
}

double percentile(std::vector<double> v, double q) {
    if (v.empty()) return 0.0;
    std::sort(v.begin(), v.end());
    return v[static_cast<std::size_t>(q * static_cast<double>(v.size() - 1) + 0.5)];
}

Pose2 poseAt(const std::vector<TimedPose>& track, double t) {
    auto it = std::lower_bound(track.begin(), track.end(), t,
                               [](const TimedPose& p, double x) { return p.t < x; });
    if (it == track.begin()) return it->pose;
    if (it == track.end()) return track.back().pose;
    const auto& a = *(it - 1);
    const double span = it->t - a.t;
    return interpolate(a.pose, it->pose, span > 0 ? (t - a.t) / span : 0.0);
}

}  // namespace

int runLive(const std::vector<std::string>& argv) {
    const Args args(
        argv, {"out", "filter", "particles", "seed", "set", "plugin-path", "duration", "drop-at"},
        {"simulated", "quiet", "help"});
    if (args.flag("help")) {
        std::fputs(kLiveUsage, stdout);
        return 0;
    }
    live::LiveConfig config = buildConfig(args);
    const auto out = args.value("out");
    if (!out) throw ConfigError(std::string("missing --out DIR\n") + kLiveUsage);
    const double drop_at = args.real("drop-at").value_or(0.0);
    if (drop_at > 0 && !config.simulated)
        throw ConfigError("option --drop-at: only with the simulated robot");
    const bool quiet = args.flag("quiet");

    // Ctrl-C from here on ends the session cleanly (outputs saved), even while connecting.
    g_interrupted = 0;
    struct sigaction sa {};
    sa.sa_handler = onInterrupt;
    sigemptyset(&sa.sa_mask);
    struct sigaction old_int {
    }, old_term{};
    sigaction(SIGINT, &sa, &old_int);
    sigaction(SIGTERM, &sa, &old_term);

    const auto registry = plugin::FilterRegistry::discover(args.values("plugin-path"));
    if (!quiet)
        for (const auto& d : registry.diagnostics())
            std::fprintf(stderr, "rbpf live: warning: %s\n", d.message.c_str());
    const ParamSet params = config.map.resolveParams(registry.filterParams(config.map.filter));
    filter::EngineConfig engine_config;
    engine_config.particles = config.map.particles;
    engine_config.seed = config.map.seed;
    engine_config.params = params;
    auto engine = registry.create(config.map.filter, engine_config);

    std::filesystem::create_directories(*out);
    const std::string rawlog = (std::filesystem::path(*out) / "live.rawlog").string();

    std::unique_ptr<live::SimulatedRobot> sim;
    if (config.simulated) {
        sim = std::make_unique<live::SimulatedRobot>(config.simulation);
        sim->start();
        config.kobuki.port = sim->kobukiPort();
        config.lidar.driver = "hokuyo";
        config.lidar.port = sim->lidarAddress();
        config.lidar.pose = config.simulation.lidar_mount;
    }
    live::KobukiDriver driver(config.kobuki);
    live::LidarDevice lidar(config.lidar);
    driver.start();
    lidar.start();
    // Both devices must stream within connect_timeout_s (Ctrl-C aborts the wait).
    const auto connected = [&](const auto& device, const auto& pred) {
        const auto end = std::chrono::steady_clock::now() +
                         std::chrono::duration<double>(config.connect_timeout_s);
        while (!g_interrupted && std::chrono::steady_clock::now() < end)
            if (device.waitUntil(pred, 0.05)) return true;
        return false;
    };
    std::ostringstream timeout_stream;
    timeout_stream << config.connect_timeout_s;
    const std::string timeout_text = timeout_stream.str();
    if (!connected(driver, [](const live::KobukiDriverStatus& s) {
            return s.link == live::LinkStatus::Connected;
        }))
        throw IoError("kobuki: cannot open " + config.kobuki.port + " (no handshake within " +
                      timeout_text + " s): " + driver.status().last_error);
    if (!connected(lidar, [](const live::LidarDeviceStatus& s) { return s.scans > 0; }))
        throw IoError("lidar: cannot open " + config.lidar.port + " (" + config.lidar.driver +
                      ", no scan within " + timeout_text + " s): " + lidar.status().last_error);
    lidar.takeScans();  // the session starts now

    live::LiveSourceOptions source_options;
    source_options.source = config.map.source;
    source_options.rawlog_path = rawlog;
    auto source_owner = std::make_unique<live::LiveSource>(driver, lidar, source_options);
    live::LiveSource& source = *source_owner;
    source.start();
    run::Runner runner(std::move(source_owner), std::move(engine));

    std::unique_ptr<live::WaypointPilot> pilot;
    if (sim) {
        live::WaypointPilotParams pp;
        pp.speed = config.simulation.speed;
        pp.turn_rate = config.simulation.turn_rate;
        pp.laps = config.simulation.laps;
        pilot =
            std::make_unique<live::WaypointPilot>(driver, sim->waypoints(), sim->truePose(), pp);
        pilot->start();
    }

    // The watcher ends the session (Ctrl-C, duration, end of tour), pulls the cables for
    // --drop-at, and samples the simulated ground truth.
    std::atomic<bool> done{false};
    std::string stop_reason = "source ended";
    std::mutex truth_mutex;
    std::vector<TimedPose> truth;
    const auto t0 = std::chrono::steady_clock::now();
    std::thread watcher([&] {
        bool dropped = false, replugged = false;
        while (!done) {
            std::this_thread::sleep_for(std::chrono::milliseconds(10));
            const double el =
                std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
            if (sim) {
                std::lock_guard<std::mutex> lock(truth_mutex);
                truth.push_back({mrpt::Clock::nowDouble(), sim->truePose()});
            }
            if (sim && drop_at > 0 && !dropped && el >= drop_at) {
                sim->lidar().dropConnection();
                sim->kobuki().closeDevice();
                dropped = true;
            }
            if (dropped && !replugged && el >= drop_at + 1.0) {
                sim->kobuki().openDevice();
                replugged = true;
            }
            if (source.stopRequested()) continue;
            if (g_interrupted)
                stop_reason = "interrupted";
            else if (config.duration_s > 0 && el >= config.duration_s)
                stop_reason = "duration";
            else if (pilot && pilot->finished())
                stop_reason = "tour complete";
            else
                continue;
            source.requestStop();
        }
    });

    ProgressLine progress(!quiet);
    std::vector<double> latency, update_latency;  // scan arrival -> engine done (s)
    std::size_t steps = 0;
    try {
        while (const auto stats = runner.step()) {
            ++steps;
            latency.push_back(mrpt::Clock::nowDouble() - runner.record().online.back().t);
            if (!(stats->flags & filter::StepStats::kSkipped))
                update_latency.push_back(latency.back());
            progress.update(steps, -1.0, stats->n_eff, stats->particles);
        }
    } catch (...) {
        done = true;
        watcher.join();
        throw;
    }
    progress.finish();
    done = true;
    watcher.join();
    sigaction(SIGINT, &old_int, nullptr);
    sigaction(SIGTERM, &old_term, nullptr);
    const double session_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (pilot) pilot->stop();
    lidar.stop();
    driver.stop();
    if (sim) sim->stop();
    if (steps == 0) throw IoError("live: no laser scans were received");

    const auto& rec = runner.record();
    const auto final_state = runner.engine().snapshot();
    run::writeMapOutputs(*out, *final_state, rec, config.map);
    run::ReportInputs report;
    report.input = rawlog;
    report.config = &config.map;
    report.params = &params;
    report.record = &rec;
    report.memory = runner.engine().memory();
    report.usage = run::currentResourceUsage();
    report.wall_seconds = session_s;
    run::writeTextFile((std::filesystem::path(*out) / "report.json").string(),
                       run::buildReportJson(report));

    double engine_s = 0.0;
    for (const auto& s : rec.steps) engine_s += s.ms / 1000.0;
    const double data_s = rec.online.back().t - rec.online.front().t;
    const double rtf = engine_s > 0 ? data_s / engine_s : 0.0;
    const double lat_mean =
        std::accumulate(latency.begin(), latency.end(), 0.0) / static_cast<double>(latency.size());
    const auto ss = source.stats();
    const auto ls = lidar.status();
    const auto ks = driver.status();

    exporter::JsonWriter j;
    j.beginObject();
    j.key("mode").value(config.simulated ? "simulated" : "hardware");
    j.key("stop_reason").value(stop_reason);
    j.key("filter").value(config.map.filter);
    j.key("particles").value(config.map.particles);
    j.key("session_seconds").value(session_s);
    j.key("data_seconds").value(data_s);
    j.key("engine_seconds").value(engine_s);
    j.key("real_time_factor").value(rtf);
    j.key("scans_received").value(ss.scans_received);
    j.key("steps_produced").value(ss.steps_produced);
    j.key("steps_recorded").value(ss.steps_recorded);
    j.key("steps_processed").value(steps);
    j.key("steps_without_odometry").value(ss.steps_without_odometry);
    j.key("odometry_samples").value(ss.odometry_samples);
    j.key("latency_ms").beginObject();
    j.key("mean").value(1000.0 * lat_mean);
    j.key("p50").value(1000.0 * percentile(latency, 0.5));
    j.key("p95").value(1000.0 * percentile(latency, 0.95));
    j.key("max").value(1000.0 * percentile(latency, 1.0));
    j.endObject();
    j.key("map_update_latency_ms").beginObject();
    j.key("updates").value(update_latency.size());
    j.key("p50").value(1000.0 * percentile(update_latency, 0.5));
    j.key("p95").value(1000.0 * percentile(update_latency, 0.95));
    j.key("max").value(1000.0 * percentile(update_latency, 1.0));
    j.endObject();
    j.key("lidar").beginObject();
    j.key("driver").value(config.lidar.mrptClass());
    j.key("port").value(config.lidar.port);
    j.key("lost").value(ls.lost_count);
    j.key("reconnects").value(ls.reconnects);
    j.key("last_error").value(ls.last_error);
    j.endObject();
    j.key("kobuki").beginObject();
    j.key("port").value(config.kobuki.port);
    j.key("packets").value(ks.packets);
    j.key("lost").value(ks.lost_count);
    j.key("reconnects").value(ks.reconnects);
    j.key("last_error").value(ks.last_error);
    j.endObject();
    if (sim) {
        const Pose2 s0 = sim->startPose();
        j.key("simulation").beginObject();
        j.key("world").value(config.simulation.world);
        j.key("world_seed").value(config.simulation.world_seed);
        j.key("start_pose").beginArray().value(s0.x).value(s0.y).value(s0.theta).endArray();
        j.key("waypoints_reached").value(pilot ? pilot->reached() : 0);
        j.key("tour_complete").value(pilot && pilot->finished());
        j.key("drop_at").value(drop_at);
        j.endObject();
    }
    j.endObject();
    run::writeTextFile((std::filesystem::path(*out) / "live.json").string(), j.str() + "\n");

    if (sim) {
        // Ground truth in the odometry frame (the start pose is its origin), at each step time.
        std::ostringstream gt;
        gt << std::fixed;
        gt.precision(6);
        const Pose2 origin = sim->startPose();
        std::lock_guard<std::mutex> lock(truth_mutex);
        for (const auto& p : rec.online) {
            const Pose2 g = poseAt(truth, p.t).ominus(origin);
            gt << p.t << ' ' << g.x << ' ' << g.y << ' ' << g.theta << '\n';
        }
        run::writeTextFile((std::filesystem::path(*out) / "ground-truth.txt").string(), gt.str());
    }

    if (!quiet)
        std::fprintf(stderr,
                     "rbpf live: %s; %zu scans received, %zu recorded, %zu mapped in %.1f s with "
                     "%s, %zu particles; real-time factor %.2f; latency mean %.1f ms, p95 %.1f "
                     "ms (map updates: %zu, p95 %.1f ms); lidar lost %llu reconnected %llu, kobuki "
                     "lost %llu reconnected %llu\n",
                     stop_reason.c_str(), static_cast<std::size_t>(ss.scans_received),
                     static_cast<std::size_t>(ss.steps_recorded), steps, session_s,
                     config.map.filter.c_str(), config.map.particles, rtf, 1000.0 * lat_mean,
                     1000.0 * percentile(latency, 0.95), update_latency.size(),
                     1000.0 * percentile(update_latency, 0.95),
                     static_cast<unsigned long long>(ls.lost_count),
                     static_cast<unsigned long long>(ls.reconnects),
                     static_cast<unsigned long long>(ks.lost_count),
                     static_cast<unsigned long long>(ks.reconnects));
    std::printf("%s\n", (std::filesystem::path(*out) / "map.png").string().c_str());
    return 0;
}

}  // namespace rbpf::cli
