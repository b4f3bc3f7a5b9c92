#pragma once

#include <rbpf/bench/BenchRunner.h>
#include <rbpf/bench/BenchSpec.h>

#include <string>
#include <vector>

namespace rbpf::bench {

/// Where and how a bench ran, for report.md.
struct BenchContext {
    std::string command_line;
    std::string commit;  ///< empty: unknown
    std::string cpu_model;
    unsigned nproc = 0;
    std::string date;           ///< UTC, ISO 8601
    double wall_seconds = 0.0;  ///< the whole bench
};

/// Machine, date and commit: `options.commit`, else `git rev-parse HEAD` run in the spec's
/// folder (empty when that fails; never throws).
BenchContext collectContext(const BenchSpec& spec, const BenchOptions& options);

/// One header line and one row per run; NaN is an empty field; text fields are quoted.
std::string resultsCsv(const std::vector<RunResult>& results);

/// Per dataset x filter x N: mean and 95 % t-interval over the seeds of every metric, the
/// target table when the spec has one, and the failed runs with their stderr tails.
std::string reportMarkdown(const BenchSpec& spec, const BenchContext& context,
                           const std::vector<RunResult>& results);

/// plots/<dataset>-ate.png, -time.png, -cpu.png, -memory.png (vs particles, one line per
/// filter or peer) and -neff.png, -alpha.png (over time, one representative run per filter:
/// largest N, first seed), -error.png and -resampling.png (worst seed per N).
/// Returns the files written. Throws IoError when a file cannot be written.
std::vector<std::string> writePlots(const BenchSpec& spec, const std::vector<RunResult>& results,
                                    const std::string& plots_dir);

/// Writes results.csv and report.md (no plots) into `out_dir`: the state of a running bench.
void writePartialOutputs(const BenchSpec& spec, const BenchContext& context,
                         const std::vector<RunResult>& results, const std::string& out_dir);

/// Writes results.csv, report.md and plots/ into `out_dir`.
void writeBenchOutputs(const BenchSpec& spec, const BenchContext& context,
                       const std::vector<RunResult>& results, const std::string& out_dir);

}  // namespace rbpf::bench
