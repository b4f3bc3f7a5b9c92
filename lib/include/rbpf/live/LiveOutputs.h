#pragma once
// What a live session leaves behind, the same from `rbpf live` and rbpf-studio: the `rbpf map`
// output folder (map files, trajectories, report.json) next to the recorded live.rawlog, plus
// live.json (session figures: real-time factor, latencies, steps received / recorded /
// processed, device losses) and, with the simulated robot, ground-truth.txt.

#include <rbpf/core/Params.h>
#include <rbpf/filter/Engine.h>
#include <rbpf/run/MapConfig.h>
#include <rbpf/run/Runner.h>

#include <cstddef>
#include <string>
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

struct LiveRunResult {
    const run::RunRecord* record = nullptr;
    const filter::Snapshot* final_state = nullptr;
    filter::MemoryStats memory;
    const run::MapConfig* config = nullptr;
    const ParamSet* params = nullptr;  ///< the resolved filter parameters
    const LiveTimings* timings = nullptr;
    std::string stop_reason;
    double session_seconds = 0.0;
    double drop_at = 0.0;  ///< simulated cable pull time (0: none)
};

/// The headline figures, as written to live.json.
struct LiveFigures {
    std::size_t steps = 0;
    double real_time_factor = 0.0;  ///< data seconds / engine seconds
    double latency_mean_ms = 0.0, latency_p95_ms = 0.0;
    std::size_t map_updates = 0;
    double update_p95_ms = 0.0;
};

/// Writes everything into `dir` (IoError naming the file that cannot be written). The run must
/// have processed at least one Step (IoError "no laser scans were received" otherwise).
LiveFigures writeLiveOutputs(const std::string& dir, LiveSession& session,
                             const LiveRunResult& run);

/// The value at quantile `q` in [0, 1] (nearest rank); 0 for an empty vector.
double percentile(std::vector<double> v, double q);

}  // namespace rbpf::live
