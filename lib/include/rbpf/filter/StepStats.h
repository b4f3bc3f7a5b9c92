#pragma once

#include <rbpf/core/Pose2.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace rbpf::filter {

/// A figure a filter reports about one step, by name: report.json writes it under the step's
/// "diagnostics" (and totals it by kind), rbpf-studio plots it. The core knows no names: each
/// filter documents its own (`rbpf filters` lists what a filter reports once it has run).
struct Diagnostic {
    enum class Kind : std::uint8_t {
        Count,  ///< how many times something happened this step; totals: the sum
        Mean,   ///< a value of this step; totals: the mean over the steps that report it
        Event,  ///< 1 when something happened this step; totals: the steps it happened on;
                ///< rbpf-studio marks these steps on its diversity plot
    };
    std::string name;  ///< snake_case, stable: a key of report.json
    double value = 0.0;
    Kind kind = Kind::Count;
};

/// What one Engine::process call did. Fields a filter does not use stay at their defaults
/// (NaN for means, 0 for counts) and are omitted from report.json.
struct StepStats {
    static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

    /// Expected per-scan conditions (not errors): bit flags.
    enum Flag : std::uint32_t {
        kNone = 0,
        kEmptyScan = 1u << 0,   ///< no valid beam: the filter only moved particles by odometry
        kNoOdometry = 1u << 1,  ///< the source had no odometry for this scan
        kSkipped = 1u << 2,     ///< motion below the update thresholds: no weight update
    };

    std::size_t index = 0;
    double timestamp = 0.0;
    std::size_t particles = 0;
    double n_eff = kNaN;                 ///< E15, after the weight update, before resampling
    double tempering = kNaN;             ///< the exponent of the weight increments (temper_cess)
    bool resampled = false;              ///< a systematic resampling happened
    std::size_t match_failures = 0;      ///< particles whose scan match failed
    std::size_t distinct_ancestors = 0;  ///< distinct previous-step parents after this step
    double ms = 0.0;                     ///< wall milliseconds spent in process()
    Pose2 best_pose;                     ///< the best particle's pose after this step
    std::uint32_t flags = kNone;
    /// What the filter reports beyond these, by name (at most one entry per name).
    std::vector<Diagnostic> diagnostics;

    /// Sets diagnostic `name` to `value` (adds it when absent).
    void set(const std::string& name, double value, Diagnostic::Kind kind) {
        Diagnostic& d = entry(name, kind);
        d.value = value;
        d.kind = kind;
    }
    /// Adds `n` to the Count `name` (0 when absent).
    void count(const std::string& name, double n) {
        entry(name, Diagnostic::Kind::Count).value += n;
    }
    /// The value of diagnostic `name`; NaN when this step does not report it.
    double diagnostic(const std::string& name) const {
        for (const auto& d : diagnostics)
            if (d.name == name) return d.value;
        return kNaN;
    }

   private:
    /// Diagnostic `name`, added at 0 with `kind` when absent.
    Diagnostic& entry(const std::string& name, Diagnostic::Kind kind) {
        for (auto& d : diagnostics)
            if (d.name == name) return d;
        return diagnostics.emplace_back(Diagnostic{name, 0.0, kind});
    }
};

}  // namespace rbpf::filter
