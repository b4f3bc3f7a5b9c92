#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace rbpf::bench {

/// One dataset of a bench: a `rbpf sim` world generated into OUT/datasets/<name>, a radish log
/// resolved against the datasets folder, or explicit files. Paths are absolute once resolved.
struct DatasetSpec {
    std::string name;
    bool simulated = false;
    std::vector<std::string> sim_args;  ///< arguments after `rbpf sim` (without --out)
    std::string log;                    ///< input of `rbpf map`
    std::string reference;              ///< `timestamp x y theta`; empty: no ATE
    std::string local_relations;        ///< empty: none
    std::string loop_relations;         ///< empty: none
    std::string truth_map;              ///< map_server YAML of the exact map; empty: none
    /// `odometry: reference`: `log` is a copy of `source_log` made by `rbpf convert
    /// --odometry-from reference` into OUT/datasets/<name>, so the filters run on exact odometry.
    bool reference_odometry = false;
    std::string source_log;  ///< the recorded log, when reference_odometry
};

/// One filter configuration; `label` names it in paths, tables and plots. A peer is another
/// program run on the same logs at the same particle counts and seeds in place of `rbpf map`:
/// MRPT's rbpf-slam (Debian's mrpt-apps), its figures from the same run as the filters'.
struct FilterSpec {
    std::string label;
    std::string filter;  ///< the filter; for a peer, its program's file name
    std::vector<std::pair<std::string, std::string>> params;  ///< passed as --set name=value
    std::string peer;         ///< non-empty: the program (PATH is searched for a bare name)
    std::string peer_config;  ///< its .ini template (absolute): @PARTICLES@, @SEED@, @OUT@
};

/// Table 3: the fewest particles whose mean `metric` (a results.csv column) reaches `threshold`
/// (at least, or at most when `higher_is_better` is false).
struct QualityTarget {
    std::string metric;
    double threshold = 0.0;
    bool higher_is_better = true;
};

/// A bench: every dataset x filter x particle count x seed is one `rbpf map` run.
struct BenchSpec {
    std::string name;
    std::string description;
    std::string notes;  ///< free text copied into report.md
    std::string path;   ///< the spec file
    std::vector<DatasetSpec> datasets;
    std::vector<FilterSpec> filters;
    std::vector<std::size_t> particles;
    std::vector<std::uint64_t> seeds;
    std::vector<std::string> map_args;  ///< extra `rbpf map` arguments for every run
    std::optional<QualityTarget> target;
    std::string datasets_dir;  ///< from the spec (relative to its folder); may be empty
};

/// Reads a spec (format: bench/README.md). Throws ConfigError naming the file and key path for
/// unknown keys, missing or bad values; IoError when the file cannot be read.
BenchSpec loadBenchSpec(const std::string& path);

/// Fills the paths of radish and explicit datasets: radish names against `datasets_dir` (the
/// --datasets option; else the spec's datasets_dir; else $RBPF_DATASETS_DIR), simulated ones
/// under `out_dir`/datasets/<name>, as are the exact-odometry copies of `odometry: reference`.
/// Throws ConfigError naming the dataset when a radish log is not found, no datasets folder is
/// known, or `odometry: reference` has no reference.
void resolveDatasets(BenchSpec& spec, const std::string& out_dir, const std::string& datasets_dir);

}  // namespace rbpf::bench
