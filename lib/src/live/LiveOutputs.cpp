#include <rbpf/core/Errors.h>
#include <rbpf/export/JsonWriter.h>
#include <rbpf/live/LiveOutputs.h>
#include <rbpf/live/LiveSession.h>
#include <rbpf/live/SimulatedRobot.h>
#include <rbpf/run/MapOutputs.h>
#include <rbpf/run/Report.h>
#include <rbpf/run/ResourceUsage.h>

#include <mrpt/core/Clock.h>

#include <algorithm>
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

std::string liveJson(LiveSession& session, const LiveRunResult& run, const LiveFigures& f,
                     double data_s, double engine_s) {
    const LiveConfig& config = session.config();
    const auto ss = session.sourceStats();
    const auto ls = session.lidar().status();
    const auto ks = session.base().status();
    const auto& all = run.timings->all();
    const auto& updates = run.timings->updates();

    exporter::JsonWriter j;
    j.beginObject();
    j.key("mode").value(config.simulated ? "simulated" : "hardware");
    j.key("stop_reason").value(run.stop_reason);
    j.key("filter").value(run.config->filter);
    j.key("particles").value(run.config->particles);
    j.key("session_seconds").value(run.session_seconds);
    j.key("data_seconds").value(data_s);
    j.key("engine_seconds").value(engine_s);
    j.key("real_time_factor").value(f.real_time_factor);
    j.key("scans_received").value(ss.scans_received);
    j.key("steps_produced").value(ss.steps_produced);
    j.key("steps_recorded").value(ss.steps_recorded);
    j.key("steps_processed").value(f.steps);
    j.key("steps_without_odometry").value(ss.steps_without_odometry);
    j.key("odometry_samples").value(ss.odometry_samples);
    j.key("latency_ms").beginObject();
    j.key("mean").value(f.latency_mean_ms);
    j.key("p50").value(1000.0 * percentile(all, 0.5));
    j.key("p95").value(f.latency_p95_ms);
    j.key("max").value(1000.0 * percentile(all, 1.0));
    j.endObject();
    j.key("map_update_latency_ms").beginObject();
    j.key("updates").value(f.map_updates);
    j.key("p50").value(1000.0 * percentile(updates, 0.5));
    j.key("p95").value(f.update_p95_ms);
    j.key("max").value(1000.0 * percentile(updates, 1.0));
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
    if (SimulatedRobot* sim = session.simulator()) {
        const Pose2 s0 = sim->startPose();
        j.key("simulation").beginObject();
        j.key("world").value(config.simulation.world);
        j.key("world_seed").value(config.simulation.world_seed);
        j.key("start_pose").beginArray().value(s0.x).value(s0.y).value(s0.theta).endArray();
        j.key("waypoints_reached").value(session.waypointsReached());
        j.key("tour_complete").value(session.tourFinished());
        j.key("drop_at").value(run.drop_at);
        // Includes the frames before the session started and any in flight at a cable pull.
        j.key("lidar_frames_sent").value(sim->lidar().stats().frames);
        j.key("lidar_connections").value(sim->lidar().stats().connections);
        j.endObject();
    }
    j.endObject();
    return j.str() + "\n";
}

}  // namespace

LiveFigures writeLiveOutputs(const std::string& dir, LiveSession& session,
                             const LiveRunResult& run) {
    const run::RunRecord& rec = *run.record;
    if (rec.steps.empty()) throw IoError("live: no laser scans were received");
    const std::filesystem::path out(dir);
    std::filesystem::create_directories(out);
    run::writeMapOutputs(dir, *run.final_state, rec, *run.config);

    run::ReportInputs report;
    report.input = session.rawlogPath();
    report.config = run.config;
    report.params = run.params;
    report.record = &rec;
    report.memory = run.memory;
    report.usage = run::currentResourceUsage();
    report.wall_seconds = run.session_seconds;
    run::writeTextFile((out / "report.json").string(), run::buildReportJson(report));

    double engine_s = 0.0;
    for (const auto& s : rec.steps) engine_s += s.ms / 1000.0;
    const double data_s = rec.online.back().t - rec.online.front().t;
    const auto& all = run.timings->all();
    LiveFigures f;
    f.steps = rec.steps.size();
    f.real_time_factor = engine_s > 0 ? data_s / engine_s : 0.0;
    f.latency_mean_ms = all.empty() ? 0.0
                                    : 1000.0 * std::accumulate(all.begin(), all.end(), 0.0) /
                                          static_cast<double>(all.size());
    f.latency_p95_ms = 1000.0 * percentile(all, 0.95);
    f.map_updates = run.timings->updates().size();
    f.update_p95_ms = 1000.0 * percentile(run.timings->updates(), 0.95);
    run::writeTextFile((out / "live.json").string(), liveJson(session, run, f, data_s, engine_s));

    if (session.simulator()) {
        // Ground truth in the odometry frame (the start pose is its origin), at each step time.
        const std::vector<TimedPose> truth = session.groundTruth();
        std::ostringstream gt;
        gt << std::fixed;
        gt.precision(6);
        for (const auto& p : rec.online) {
            const Pose2 g = poseAt(truth, p.t);
            gt << p.t << ' ' << g.x << ' ' << g.y << ' ' << g.theta << '\n';
        }
        run::writeTextFile((out / "ground-truth.txt").string(), gt.str());
    }
    return f;
}

}  // namespace rbpf::live
