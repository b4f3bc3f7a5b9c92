#pragma once

#include <rbpf/core/Params.h>
#include <rbpf/filter/Engine.h>
#include <rbpf/run/MapConfig.h>
#include <rbpf/run/ResourceUsage.h>
#include <rbpf/run/Runner.h>

#include <string>

namespace rbpf::run {

/// What report.json is made of.
struct ReportInputs {
    std::string input;  ///< the log's path
    const MapConfig* config = nullptr;
    const ParamSet* params = nullptr;  ///< resolved filter parameters
    const RunRecord* record = nullptr;
    filter::MemoryStats memory;
    ResourceUsage usage;
    double wall_seconds = 0.0;
    std::string stop_reason;     ///< why the run ended (Session::stopReason)
    std::string resumed_from;    ///< the session file the run was resumed from, or empty
    std::size_t resumed_at = 0;  ///< the steps that file held
};

/// report.json: inputs, parameters, seed, why the run ended, per-step stats and totals (wall and
/// CPU seconds, peak memory, map bytes per particle, resampling count).
std::string buildReportJson(const ReportInputs& in);

}  // namespace rbpf::run
