#include <rbpf/export/JsonWriter.h>
#include <rbpf/run/Report.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

namespace rbpf::run {

namespace {

using exporter::JsonWriter;

void writeParam(JsonWriter& j, const ParamValue& v) {
    if (const auto* b = std::get_if<bool>(&v))
        j.value(*b);
    else if (const auto* i = std::get_if<std::int64_t>(&v))
        j.value(*i);
    else if (const auto* d = std::get_if<double>(&v))
        j.value(*d);
    else
        j.value(std::get<std::string>(v));
}

void writeCount(JsonWriter& j, const char* name, std::size_t n) {
    if (n) j.key(name).value(static_cast<std::uint64_t>(n));
}

void writeMean(JsonWriter& j, const char* name, double v) {
    if (!std::isnan(v)) j.key(name).value(v);
}

void writeStep(JsonWriter& j, const filter::StepStats& s) {
    j.beginObject();
    j.key("i").value(static_cast<std::uint64_t>(s.index));
    j.key("t").value(s.timestamp);
    j.key("n_eff").value(s.n_eff);
    j.key("resampled").value(s.resampled);
    j.key("ms").value(s.ms);
    writeMean(j, "tempering", s.tempering);
    writeCount(j, "match_failures", s.match_failures);
    if (!s.diagnostics.empty()) {
        j.key("diagnostics").beginObject();
        for (const auto& d : s.diagnostics) j.key(d.name).value(d.value);
        j.endObject();
    }
    j.key("distinct_ancestors").value(static_cast<std::uint64_t>(s.distinct_ancestors));
    if (s.flags) {
        j.key("flags").beginArray();
        if (s.flags & filter::StepStats::kEmptyScan) j.value("empty_scan");
        if (s.flags & filter::StepStats::kNoOdometry) j.value("no_odometry");
        if (s.flags & filter::StepStats::kSkipped) j.value("skipped");
        j.endArray();
    }
    j.endObject();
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

    JsonWriter j(1);
    j.beginObject();
    j.key("rbpf_version").value(RBPF_VERSION);
    j.key("input").value(in.input);
    j.key("filter").beginObject();
    j.key("name").value(in.config->filter);
    j.key("particles").value(static_cast<std::uint64_t>(in.config->particles));
    j.key("seed").value(static_cast<std::uint64_t>(in.config->seed));
    j.key("params").beginObject();
    for (const auto& [name, v] : in.params->values()) {
        j.key(name);
        writeParam(j, v);
    }
    j.endObject();
    j.endObject();
    j.key("source").beginObject();
    j.key("min_range").value(in.config->source.min_range);
    j.endObject();

    j.key("totals").beginObject();
    j.key("steps").value(static_cast<std::uint64_t>(rec.steps.size()));
    j.key("filter_updates").value(static_cast<std::uint64_t>(updates));
    j.key("empty_scans").value(static_cast<std::uint64_t>(empty));
    j.key("resampling_count").value(static_cast<std::uint64_t>(resamplings));
    j.key("wall_seconds").value(in.wall_seconds);
    j.key("cpu_seconds").value(in.usage.cpu_seconds);
    j.key("peak_rss_bytes").value(static_cast<std::uint64_t>(in.usage.peak_rss_bytes));
    j.key("ms_per_step_mean").value(n > 0 ? ms_total / n : 0.0);
    j.key("ms_per_step_max").value(ms_max);
    j.key("map_bytes_per_particle").value(in.memory.map_bytes_per_particle);
    j.key("map_bytes_total").value(in.memory.map_bytes_total);
    j.key("diagnostics").beginObject();
    for (const Total& t : totals) {
        j.key(t.name);
        if (t.kind == filter::Diagnostic::Kind::Mean) {
            if (t.steps)
                j.value(t.sum / static_cast<double>(t.steps));
            else
                j.null();
        } else {
            j.value(t.sum);
        }
    }
    j.endObject();
    j.endObject();

    j.key("steps").beginArray();
    for (const auto& s : rec.steps) writeStep(j, s);
    j.endArray();
    j.endObject();
    return j.str() + "\n";
}

}  // namespace rbpf::run
