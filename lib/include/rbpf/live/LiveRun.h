#pragma once
// A live mapping run, the same from `rbpf live` and rbpf-studio's Live menu: a run::Session
// over a LiveSession's Steps, with a LiveRun as its extension. The LiveRun ends the session
// (Ctrl-C, the configured duration, the end of the simulated tour, or Session::requestStop()),
// times each Step, and beside the `rbpf map` output folder writes live.json (real-time factor,
// latencies, Steps received / recorded / processed, device losses) and, with the simulated
// robot, ground-truth.txt. The recording, live.rawlog, is written as Steps arrive.

#include <rbpf/live/LiveConfig.h>
#include <rbpf/run/Session.h>

#include <atomic>
#include <cstddef>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace rbpf::live {

class LiveSession;

/// Latency of each processed Step: scan arrival (the Step's time) to the engine done.
class LiveTimings {
   public:
    /// Call right after Runner::step() returned `stats` (its Step is record.online.back()).
    void onStep(const run::RunRecord& record, const filter::StepStats& stats);
    const std::vector<double>& all() const { return all_s_; }
    const std::vector<double>& updates() const { return updates_s_; }  ///< map updates only

   private:
    std::vector<double> all_s_, updates_s_;
};

/// The headline figures, as written to live.json.
struct LiveFigures {
    std::size_t steps = 0;
    double real_time_factor = 0.0;  ///< data seconds / engine seconds
    double latency_mean_ms = 0.0, latency_p95_ms = 0.0;
    std::size_t map_updates = 0;
    double update_p95_ms = 0.0;
};

struct LiveRunOptions {
    /// Polled every 10 ms: true ends the session ("interrupted"; `rbpf live`'s Ctrl-C). Also
    /// aborts the wait for the devices.
    std::function<bool()> interrupted;
    /// Simulated robot only: pull both cables this many seconds in (TCP dropped, pty closed for
    /// 1 s); 0: never.
    double drop_at = 0.0;
};

class LiveRun : public run::SessionExtension {
   public:
    LiveRun(std::shared_ptr<LiveSession> session, LiveRunOptions options);
    ~LiveRun() override;

    void stopSource() override;
    std::string stopReason() const override;
    void onStep(const run::RunRecord& record, const filter::StepStats& stats) override;
    void sourceEnded() override;
    void finish(const std::string& dir, const run::Session& session) override;

    LiveSession& live() { return *session_; }
    const std::shared_ptr<LiveSession>& liveSession() const { return session_; }
    const LiveTimings& timings() const { return timings_; }
    /// What finish() wrote to live.json.
    const LiveFigures& figures() const { return figures_; }

   private:
    void watch();

    std::shared_ptr<LiveSession> session_;
    LiveRunOptions options_;
    LiveTimings timings_;
    LiveFigures figures_;
    mutable std::mutex mutex_;
    std::string reason_;  ///< under mutex_
    std::atomic<bool> done_{false};
    std::thread watcher_;
};

/// Starts a live session (LiveSession::start: waits while the devices connect; IoError naming
/// the one that does not), recording to `out_dir`/live.rawlog, and the Session that maps it
/// with config.map; the simulated robot starts its tour. The Session's extension is the
/// LiveRun.
std::unique_ptr<run::Session> startLiveRun(const LiveConfig& config, const std::string& out_dir,
                                           std::shared_ptr<const plugin::FilterRegistry> registry,
                                           const run::SessionOptions& session_options,
                                           LiveRunOptions options = {});

/// The value at quantile `q` in [0, 1] (nearest rank); 0 for an empty vector.
double percentile(std::vector<double> v, double q);

}  // namespace rbpf::live
