#pragma once

#include <rbpf/core/Pose2.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>

namespace rbpf::filter {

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
    double n_eff = kNaN;               ///< E15, after the weight update, before resampling
    double tempering = kNaN;           ///< the exponent of the weight increments (temper_cess)
    bool resampled = false;            ///< a systematic resampling happened
    bool ga_round = false;             ///< a genetic resampling round happened (annealed-ga)
    double alpha_mean = kNaN;          ///< mean motion-model share in the proposal (E9)
    double match_quality_mean = kNaN;  ///< mean scan-match quality in [0, 1]
    std::size_t match_failures = 0;    ///< particles whose scan match failed
    std::size_t class_high = 0, class_medium = 0, class_low = 0;  ///< E18 class sizes
    std::size_t crossovers = 0, mutations = 0;
    std::size_t mh_proposals = 0, mh_accepts = 0;
    std::size_t distinct_ancestors = 0;  ///< distinct previous-step parents after this step
    double ms = 0.0;                     ///< wall milliseconds spent in process()
    Pose2 best_pose;                     ///< the best particle's pose after this step
    std::uint32_t flags = kNone;
};

}  // namespace rbpf::filter
