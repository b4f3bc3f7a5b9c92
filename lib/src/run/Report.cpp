#include <rbpf/export/ParamJson.h>
#include <rbpf/run/Report.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

namespace rbpf::run {

namespace {

using Json = nlohmann::ordered_json;

Json stepJson(const filter::StepStats& s) {
    Json j;
    j["i"] = s.index;
    j["t"] = s.timestamp;
    j["n_eff"] = s.n_eff;
    j["resampled"] = s.resampled;
    j["ms"] = s.ms;
    if (!std::isnan(s.tempering)) j["tempering"] = s.tempering;
    if (s.match_failures) j["match_failures"] = s.match_failures;
    if (!s.diagnostics.empty()) {
        Json& d = j["diagnostics"];
        for (const auto& x : s.diagnostics) d[x.name] = x.value;
    }
    j["distinct_ancestors"] = s.distinct_ancestors;
    if (s.flags) {
        Json& f = j["flags"] = Json::array();
        if (s.flags & filter::StepStats::kEmptyScan) f.push_back("empty_scan");
        if (s.flags & filter::StepStats::kNoOdometry) f.push_back("no_odometry");
        if (s.flags & filter::StepStats::kSkipped) f.push_back("skipped");
    }
    return j;
}

}  // namespace

std::string buildReportJson(const ReportInputs& in) {
    const RunRecord& rec = *in.record;
    std::size_t resamplings = 0, updates = 0, empty = 0;
    double ms_total = 0.0, ms_max = 0.0;
    // Each diagnostic's total, in the order the filter first reported it: Counts and Events
    // summed, Means averaged over the steps that report them.
    struct Total {
        std::string name;
        filter::Diagnostic::Kind kind;
        double sum = 0.0;
        std::size_t steps = 0;
    };
    std::vector<Total> totals;
    for (const auto& s : rec.steps) {
        for (const auto& d : s.diagnostics) {
            auto it = std::find_if(totals.begin(), totals.end(),
                                   [&](const Total& t) { return t.name == d.name; });
            if (it == totals.end()) it = totals.insert(totals.end(), Total{d.name, d.kind});
            if (!std::isfinite(d.value)) continue;
            it->sum += d.value;
            ++it->steps;
        }
        resamplings += s.resampled;
        updates += !(s.flags & filter::StepStats::kSkipped);
        empty += (s.flags & filter::StepStats::kEmptyScan) != 0;
        ms_total += s.ms;
        ms_max = std::max(ms_max, s.ms);
    }
    const double n = static_cast<double>(rec.steps.size());

    Json j;
    j["rbpf_version"] = RBPF_VERSION;
    j["input"] = in.input;
    Json& run = j["filter"];
    run["name"] = in.config->filter;
    run["particles"] = in.config->particles;
    run["seed"] = in.config->seed;
    Json& params = run["params"] = Json::object();
    for (const auto& [name, v] : in.params->values()) params[name] = exporter::paramJson(v);
    j["source"]["min_range"] = in.config->source.min_range;
    j["stop_reason"] = in.stop_reason;
    if (!in.resumed_from.empty()) {
        j["resumed"]["from"] = in.resumed_from;
        j["resumed"]["at_step"] = in.resumed_at;
    }

    Json& t = j["totals"];
    t["steps"] = rec.steps.size();
    t["filter_updates"] = updates;
    t["empty_scans"] = empty;
    t["resampling_count"] = resamplings;
    t["wall_seconds"] = in.wall_seconds;
    t["cpu_seconds"] = in.usage.cpu_seconds;
    t["peak_rss_bytes"] = in.usage.peak_rss_bytes;
    t["ms_per_step_mean"] = n > 0 ? ms_total / n : 0.0;
    t["ms_per_step_max"] = ms_max;
    t["map_bytes_per_particle"] = in.memory.map_bytes_per_particle;
    t["map_bytes_total"] = in.memory.map_bytes_total;
    Json& diagnostics = t["diagnostics"] = Json::object();
    for (const Total& d : totals) {
        if (d.kind != filter::Diagnostic::Kind::Mean)
            diagnostics[d.name] = d.sum;
        else if (d.steps)
            diagnostics[d.name] = d.sum / static_cast<double>(d.steps);
        else
            diagnostics[d.name] = nullptr;
    }

    Json& steps = j["steps"] = Json::array();
    for (const auto& s : rec.steps) steps.push_back(stepJson(s));
    return j.dump(1) + "\n";
}

}  // namespace rbpf::run
