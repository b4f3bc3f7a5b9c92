#include "JsonReader.h"

#include <rbpf/bench/BenchReport.h>
#include <rbpf/bench/Plot.h>
#include <rbpf/bench/Stats.h>
#include <rbpf/core/Errors.h>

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

// Per-step `key` of a run's report.json against seconds since the first step.
Series overTime(const RunResult& run, const std::string& key) {
    Series s;
    s.label = run.label + " (N" + std::to_string(run.particles) + ")";
    const std::string path = (fs::path(run.dir) / "report.json").string();
    std::ifstream in(path, std::ios::binary);
    if (!in) return s;
    std::stringstream text;
    text << in.rdbuf();
    JsonValue report;
    try {
        report = parseJson(text.str(), path);
    } catch (const IoError&) {
        return s;
    }
    double t0 = std::nan("");
    for (const auto& step : report["steps"].items) {
        const double t = step["t"].number(), v = step[key].number();
        if (!std::isfinite(t)) continue;
        if (!std::isfinite(t0)) t0 = t;
        if (!std::isfinite(v)) continue;
        s.x.push_back(t - t0);
        s.y.push_back(v);
    }
    return s;
}

}  // namespace

std::vector<std::string> writePlots(const BenchSpec& spec, const std::vector<RunResult>& results,
                                    const std::string& plots_dir) {
    std::vector<std::string> written;
    for (const auto& d : spec.datasets) {
        std::vector<Series> ate, time, neff, alpha;
        for (const auto& f : spec.filters) {
            ate.push_back(perParticles(results, d.name, f.label, &RunResult::ate_rmse));
            time.push_back(perParticles(results, d.name, f.label, &RunResult::wall_s));
            const RunResult* rep = nullptr;
            for (const auto& r : results)
                if (r.ok && r.dataset == d.name && r.label == f.label &&
                    (!rep || r.particles > rep->particles ||
                     (r.particles == rep->particles && r.seed < rep->seed)))
                    rep = &r;
            if (!rep) continue;
            neff.push_back(overTime(*rep, "n_eff"));
            if (Series a = overTime(*rep, "alpha_mean"); !a.x.empty()) alpha.push_back(a);
        }
        const std::string base = (fs::path(plots_dir) / d.name).string();
        writeLinePlot(base + "-ate.png", d.name + ": ATE RMSE vs particles (mean over seeds)",
                      "particles", "ATE RMSE (m)", ate);
        writeLinePlot(base + "-time.png", d.name + ": wall time vs particles (mean over seeds)",
                      "particles", "wall time (s)", time);
        writeLinePlot(base + "-neff.png", d.name + ": N_eff per filter update (one run each)",
                      "log time (s)", "N_eff", neff);
        writeLinePlot(base + "-alpha.png", d.name + ": mean alpha per filter update (one run each)",
                      "log time (s)", "alpha", alpha);
        for (const char* k : {"-ate.png", "-time.png", "-neff.png", "-alpha.png"})
            written.push_back(base + k);
    }
    return written;
}

}  // namespace rbpf::bench
