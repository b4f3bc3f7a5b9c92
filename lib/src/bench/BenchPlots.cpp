#include "ReportJson.h"

#include <rbpf/bench/BenchReport.h>
#include <rbpf/bench/Plot.h>
#include <rbpf/bench/Stats.h>
#include <rbpf/core/Errors.h>
#include <rbpf/eval/Ate.h>
#include <rbpf/eval/TrajectoryIO.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace rbpf::bench {

namespace fs = std::filesystem;

namespace {

// Mean over the finished seeds of `field` per particle count, for one dataset and filter.
Series perParticles(const std::vector<RunResult>& results, const std::string& dataset,
                    const std::string& label, double RunResult::*field) {
    Series s;
    s.label = label;
    std::vector<std::size_t> ns;
    for (const auto& r : results)
        if (r.dataset == dataset && r.label == label) ns.push_back(r.particles);
    std::sort(ns.begin(), ns.end());
    ns.erase(std::unique(ns.begin(), ns.end()), ns.end());
    for (std::size_t n : ns) {
        std::vector<double> v;
        for (const auto& r : results)
            if (r.dataset == dataset && r.label == label && r.particles == n && r.ok)
                v.push_back(r.*field);
        const Interval iv = meanInterval95(v);
        if (iv.n == 0) continue;
        s.x.push_back(static_cast<double>(n));
        s.y.push_back(iv.mean);
    }
    return s;
}

// Per-step `key` of a run's report.json, or of its "diagnostics" (what the filter reports by
// name), against seconds since the first step (a boolean reads as 0 or 1).
Series overTime(const RunResult& run, const std::string& key, bool diagnostic = false) {
    Series s;
    s.label = run.label + " (N" + std::to_string(run.particles) + ")";
    nlohmann::json report;
    try {
        report = readReportJson((fs::path(run.dir) / "report.json").string());
    } catch (const IoError&) {
        return s;
    }
    const auto steps = report.find("steps");
    if (steps == report.end() || !steps->is_array()) return s;
    double t0 = std::nan("");
    for (const auto& step : *steps) {
        const double t = numberAt(step, {"t"});
        const double v = diagnostic ? numberAt(step, {"diagnostics", key.c_str()})
                                    : numberAt(step, {key.c_str()});
        if (!std::isfinite(t)) continue;
        if (!std::isfinite(t0)) t0 = t;
        if (!std::isfinite(v)) continue;
        s.x.push_back(t - t0);
        s.y.push_back(v);
    }
    return s;
}

// Logs without timestamps (all times equal): each point's index instead. True when it did.
bool indexIfUntimed(std::vector<Series>& series) {
    for (const Series& s : series)
        if (!s.x.empty() && *std::max_element(s.x.begin(), s.x.end()) > 0.0) return false;
    for (Series& s : series)
        for (std::size_t i = 0; i < s.x.size(); ++i) s.x[i] = static_cast<double>(i);
    return true;
}

// A run's position error per pose after the ATE alignment against `reference`, over seconds
// since its first pose; empty when either file cannot be read.
Series errorOverTime(const RunResult& run, const std::string& reference) {
    Series s;
    s.label = run.label + " (N" + std::to_string(run.particles) + ", seed " +
              std::to_string(run.seed) + ")";
    try {
        const auto estimate = eval::readTrajectory((fs::path(run.dir) / "trajectory.txt").string());
        const auto ate = eval::computeAte(estimate, eval::readTrajectory(reference));
        for (std::size_t i = 0; i < ate.errors.size(); ++i) {
            s.x.push_back(estimate[ate.indices[i]].t - estimate[ate.indices.front()].t);
            s.y.push_back(ate.errors[i]);
        }
    } catch (const IoError&) {
        s.x.clear();
        s.y.clear();
    }
    return s;
}

// Resampling rounds so far (report.json's per-step `resampled`) over seconds since the first step.
Series resamplingsOverTime(const RunResult& run) {
    Series s = overTime(run, "resampled");
    s.label = run.label + " (N" + std::to_string(run.particles) + ", seed " +
              std::to_string(run.seed) + ")";
    double so_far = 0.0;
    for (double& v : s.y) v = so_far += v;
    return s;
}

// Per filter and particle count, the finished run with the largest ATE: the failures are
// what the per-step error and resampling plots are for.
std::vector<const RunResult*> worstRuns(const std::vector<RunResult>& results,
                                        const std::string& dataset, const std::string& label) {
    std::vector<const RunResult*> worst;
    for (const auto& r : results) {
        if (!r.ok || r.dataset != dataset || r.label != label || !std::isfinite(r.ate_rmse))
            continue;
        auto it = std::find_if(worst.begin(), worst.end(),
                               [&](const RunResult* w) { return w->particles == r.particles; });
        if (it == worst.end())
            worst.push_back(&r);
        else if (r.ate_rmse > (*it)->ate_rmse)
            *it = &r;
    }
    std::sort(worst.begin(), worst.end(),
              [](const RunResult* a, const RunResult* b) { return a->particles < b->particles; });
    return worst;
}

}  // namespace

std::vector<std::string> writePlots(const BenchSpec& spec, const std::vector<RunResult>& results,
                                    const std::string& plots_dir) {
    std::vector<std::string> written;
    for (const auto& d : spec.datasets) {
        std::vector<Series> ate, time, cpu, memory, neff, alpha, error, resampled;
        for (const auto& f : spec.filters) {
            for (const RunResult* w : worstRuns(results, d.name, f.label)) {
                if (!d.reference.empty())
                    if (Series e = errorOverTime(*w, d.reference); !e.x.empty()) error.push_back(e);
                resampled.push_back(resamplingsOverTime(*w));
            }
            ate.push_back(perParticles(results, d.name, f.label, &RunResult::ate_rmse));
            time.push_back(perParticles(results, d.name, f.label, &RunResult::wall_s));
            cpu.push_back(perParticles(results, d.name, f.label, &RunResult::cpu_s));
            memory.push_back(perParticles(results, d.name, f.label, &RunResult::peak_rss_mb));
            const RunResult* rep = nullptr;
            for (const auto& r : results)
                if (r.ok && r.dataset == d.name && r.label == f.label &&
                    (!rep || r.particles > rep->particles ||
                     (r.particles == rep->particles && r.seed < rep->seed)))
                    rep = &r;
            if (!rep) continue;
            neff.push_back(overTime(*rep, "n_eff"));
            if (Series a = overTime(*rep, "alpha_mean", true); !a.x.empty()) alpha.push_back(a);
        }
        const std::string base = (fs::path(plots_dir) / d.name).string();
        writeLinePlot(base + "-ate.png", d.name + ": ATE RMSE vs particles (mean over seeds)",
                      "particles", "ATE RMSE (m)", ate);
        writeLinePlot(base + "-time.png", d.name + ": wall time vs particles (mean over seeds)",
                      "particles", "wall time (s)", time);
        writeLinePlot(base + "-cpu.png", d.name + ": CPU time vs particles (mean over seeds)",
                      "particles", "CPU time (s)", cpu);
        writeLinePlot(base + "-memory.png",
                      d.name + ": peak resident memory vs particles (mean over seeds)", "particles",
                      "peak resident memory (MiB)", memory);
        const auto axis = [](std::vector<Series>& series, const char* what) {
            return indexIfUntimed(series) ? std::string(what) : std::string("log time (s)");
        };
        std::string x_label = axis(neff, "filter update");
        writeLinePlot(base + "-neff.png", d.name + ": N_eff per filter update (one run each)",
                      x_label, "N_eff", neff);
        x_label = axis(alpha, "filter update");
        writeLinePlot(base + "-alpha.png", d.name + ": mean alpha per filter update (one run each)",
                      x_label, "alpha", alpha);
        for (const char* k :
             {"-ate.png", "-time.png", "-cpu.png", "-memory.png", "-neff.png", "-alpha.png"})
            written.push_back(base + k);
        if (!error.empty()) {
            x_label = axis(error, "pose");
            writeLinePlot(base + "-error.png",
                          d.name + ": position error after alignment, worst seed per N", x_label,
                          "error (m)", error);
            written.push_back(base + "-error.png");
        }
        x_label = axis(resampled, "filter update");
        writeLinePlot(base + "-resampling.png",
                      d.name + ": resampling rounds so far, worst seed per N", x_label, "rounds",
                      resampled);
        written.push_back(base + "-resampling.png");
    }
    return written;
}

}  // namespace rbpf::bench
