#pragma once

#include <rbpf/bench/BenchSpec.h>

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace rbpf::bench {

/// How a bench is run.
struct BenchOptions {
    std::string out_dir;
    std::string exe;           ///< the `rbpf` executable spawned for sim and map runs
    std::size_t jobs = 1;      ///< at most this many runs at once
    std::string datasets_dir;  ///< --datasets; see resolveDatasets
    std::string command_line;  ///< the exact bench command, for report.md
    std::string commit;        ///< git commit; empty: `git rev-parse HEAD` near the spec, if any
    /// Run nothing: score the run folders already in OUT (a missing report.json is "not
    /// finished"), e.g. to redo the tables and plots after an interrupted bench.
    bool rescore_only = false;
    /// Polled between runs: true stops the bench: no new run is started, the running ones are
    /// sent SIGTERM (`rbpf map` then writes what it mapped and exits 4; such a run is reported
    /// as interrupted, not scored), and runBenchmark returns what finished.
    std::function<bool()> interrupted;
};

/// One run's outcome and metrics (NaN where not measured). A failed run keeps its exit code
/// (128 + the signal for a run killed by one) and the tail of its stderr, after the signal's
/// name when it was killed.
struct RunResult {
    std::string dataset, label, filter;
    std::size_t particles = 0;
    std::uint64_t seed = 0;
    std::string dir;  ///< OUT/runs/<dataset>/<label>/N<n>/s<seed>
    bool ok = false;
    int exit_code = -1;
    std::string error;
    double ate_rmse, local_trans_m, local_rot_deg, loop_trans_m, loop_rot_deg;
    double map_precision, map_recall, map_f1, map_false_occupied;
    double wall_s, cpu_s, peak_rss_mb, ms_per_scan, resampling_count, ga_rounds,
        distinct_ancestors_mean;
    double n_eff_mean, alpha_mean;
    RunResult();
};

/// Progress callback: runs done, total, running now.
using ProgressFn = std::function<void(std::size_t done, std::size_t total, std::size_t running)>;
/// Called after each finished run with every result so far (runs not finished yet are failed
/// with error "not finished"), e.g. to keep a partial results.csv on disk.
using RunFinishedFn = std::function<void(const std::vector<RunResult>& results)>;

/// Generates the simulated datasets (once: an existing OUT/datasets/<name>/sim.yaml is reused),
/// then runs every combination as a separate `exe map` process (for a peer, its program on the
/// log converted to sensory frames, OUT/datasets/<name>/peer-frames.rawlog), at most `jobs` at
/// once, each writing stdout.txt/stderr.txt into its folder, and scores it (scoreRun). Never throws
/// for a failing run; throws IoError when OUT cannot be created or a process cannot be spawned.
std::vector<RunResult> runBenchmark(const BenchSpec& spec, const BenchOptions& options,
                                    const ProgressFn& progress = {},
                                    const RunFinishedFn& on_finished = {});

/// Scores a finished run folder against its dataset: report.json totals and step means,
/// ATE and relative errors (rbpf/eval), map quality (compareMaps) when a truth map exists.
/// Sets ok = false with the reason in `error` when a file is missing or malformed.
void scoreRun(RunResult& run, const DatasetSpec& dataset);
/// Scores a finished peer's folder: peer.json (what the bench measured of the process), the
/// peer's trajectory (written as trajectory.txt) against the reference, its ms per scan.
void scorePeerRun(RunResult& run, const DatasetSpec& dataset);

/// The last `max_bytes` of a text file (whole lines where possible); empty when unreadable.
std::string fileTail(const std::string& path, std::size_t max_bytes = 600);

}  // namespace rbpf::bench
