#include <rbpf/bench/BenchReport.h>
#include <rbpf/bench/Stats.h>
#include <rbpf/core/Errors.h>
#include <rbpf/core/NumberText.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <thread>

namespace rbpf::bench {

namespace fs = std::filesystem;

namespace {

struct Metric {
    const char* column;
    const char* title;
    double RunResult::*field;
    int digits;
};

// The numeric columns of results.csv, in order; the report's tables pick from them.
const std::vector<Metric>& metrics() {
    static const std::vector<Metric> kMetrics = {
        {"ate_rmse_m", "ATE RMSE (m)", &RunResult::ate_rmse, 3},
        {"local_trans_m", "local err (m)", &RunResult::local_trans_m, 3},
        {"local_rot_deg", "local err (deg)", &RunResult::local_rot_deg, 2},
        {"loop_trans_m", "loop err (m)", &RunResult::loop_trans_m, 3},
        {"loop_rot_deg", "loop err (deg)", &RunResult::loop_rot_deg, 2},
        {"map_precision", "map precision", &RunResult::map_precision, 3},
        {"map_recall", "map recall", &RunResult::map_recall, 3},
        {"map_f1", "map F1", &RunResult::map_f1, 3},
        {"map_false_occupied", "false-occupied", &RunResult::map_false_occupied, 4},
        {"wall_s", "wall (s)", &RunResult::wall_s, 2},
        {"cpu_s", "CPU (s)", &RunResult::cpu_s, 2},
        {"peak_rss_mb", "peak RSS (MiB)", &RunResult::peak_rss_mb, 0},
        {"ms_per_scan", "ms/scan", &RunResult::ms_per_scan, 2},
        {"resampling_count", "resamplings", &RunResult::resampling_count, 1},
        {"ga_rounds", "GA rounds", &RunResult::ga_rounds, 1},
        {"distinct_ancestors_mean", "distinct ancestors", &RunResult::distinct_ancestors_mean, 1},
        {"n_eff_mean", "mean N_eff", &RunResult::n_eff_mean, 1},
        {"alpha_mean", "mean alpha", &RunResult::alpha_mean, 3},
    };
    return kMetrics;
}

const Metric* findMetric(const std::string& column) {
    for (const auto& m : metrics())
        if (column == m.column) return &m;
    return nullptr;
}

std::string csvQuote(const std::string& s) {
    std::string q = "\"";
    for (char c : s) q += (c == '"') ? std::string("\"\"") : std::string(1, c == '\n' ? ' ' : c);
    return q + "\"";
}

std::string fixed(double v, int digits) {
    if (!std::isfinite(v)) return "-";
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*f", digits, v);
    return buf;
}

std::string cellText(const Interval& iv, int digits) {
    if (iv.n == 0) return "-";
    if (!std::isfinite(iv.half_width)) return fixed(iv.mean, digits);
    return fixed(iv.mean, digits) + " ± " + fixed(iv.half_width, digits);
}

std::string runCommand(const std::string& command) {
    std::string out;
    if (FILE* p = popen(command.c_str(), "r")) {
        char buf[256];
        while (std::fgets(buf, sizeof buf, p)) out += buf;
        if (pclose(p) != 0) out.clear();
    }
    while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
    return out;
}

// Runs grouped by dataset, then label (spec order), then N: the seeds of one cell.
using Key = std::tuple<std::string, std::string, std::size_t>;
std::map<Key, std::vector<const RunResult*>> groupRuns(const std::vector<RunResult>& results) {
    std::map<Key, std::vector<const RunResult*>> g;
    for (const auto& r : results) g[{r.dataset, r.label, r.particles}].push_back(&r);
    return g;
}

/// `field` of the runs that finished, in order.
std::vector<double> okValues(const std::vector<const RunResult*>& runs, double RunResult::*field) {
    std::vector<double> v;
    for (const auto* r : runs)
        if (r->ok) v.push_back(r->*field);
    return v;
}

Interval metricInterval(const std::vector<const RunResult*>& runs, double RunResult::*field) {
    return meanInterval95(okValues(runs, field));
}

bool anyFinite(const std::vector<RunResult>& results, const std::string& dataset,
               double RunResult::*field) {
    for (const auto& r : results)
        if (r.dataset == dataset && r.ok && std::isfinite(r.*field)) return true;
    return false;
}

std::vector<std::size_t> sortedParticles(const BenchSpec& spec) {
    std::vector<std::size_t> n = spec.particles;
    std::sort(n.begin(), n.end());
    n.erase(std::unique(n.begin(), n.end()), n.end());
    return n;
}

void table(std::ostringstream& md, const BenchSpec& spec, const std::vector<RunResult>& results,
           const std::string& dataset, const std::vector<const char*>& columns) {
    const auto groups = groupRuns(results);
    std::vector<const Metric*> used;
    for (const char* c : columns)
        if (const Metric* m = findMetric(c); m && anyFinite(results, dataset, m->field))
            used.push_back(m);
    if (used.empty()) return;
    md << "| filter | N | ok/runs |";
    for (const auto* m : used) md << " " << m->title << " |";
    md << "\n|---|---:|---:|";
    for (std::size_t i = 0; i < used.size(); ++i) md << "---:|";
    md << "\n";
    for (const auto& f : spec.filters)
        for (std::size_t n : sortedParticles(spec)) {
            const auto it = groups.find({dataset, f.label, n});
            if (it == groups.end()) continue;
            std::size_t ok = 0;
            for (const auto* r : it->second) ok += r->ok;
            md << "| " << f.label << " | " << n << " | " << ok << "/" << it->second.size() << " |";
            for (const auto* m : used)
                md << " " << cellText(metricInterval(it->second, m->field), m->digits) << " |";
            md << "\n";
        }
    md << "\n";
}

/// Per filter and N: ATE and loop error as mean / median / worst over the seeds, the runs whose
/// ATE is over 1 m, and mean CPU seconds: what a default is judged on (docs/TUNING.md).
void robustnessTable(std::ostringstream& md, const BenchSpec& spec,
                     const std::vector<RunResult>& results, const std::string& dataset) {
    const auto groups = groupRuns(results);
    const bool loops = anyFinite(results, dataset, &RunResult::loop_trans_m);
    md << "| filter | N | ok/runs | ATE mean / median / worst (m) |"
       << (loops ? " loop err mean / median / worst (m) |" : "")
       << " runs over 1 m | CPU (s) |\n|---|---:|---:|---:|" << (loops ? "---:|" : "")
       << "---:|---:|\n";
    const auto triple = [](const Spread& s) {
        return s.n ? fixed(s.mean, 3) + " / " + fixed(s.median, 3) + " / " + fixed(s.worst, 3)
                   : std::string("-");
    };
    for (const auto& f : spec.filters)
        for (std::size_t n : sortedParticles(spec)) {
            const auto it = groups.find({dataset, f.label, n});
            if (it == groups.end()) continue;
            const std::vector<double> ate = okValues(it->second, &RunResult::ate_rmse);
            const Spread a = spreadOf(ate, 1.0);
            md << "| " << f.label << " | " << n << " | " << ate.size() << "/" << it->second.size()
               << " | " << triple(a) << " |";
            if (loops)
                md << " " << triple(spreadOf(okValues(it->second, &RunResult::loop_trans_m), 1.0))
                   << " |";
            md << " " << (a.n ? std::to_string(a.over) : std::string("-")) << " | "
               << fixed(metricInterval(it->second, &RunResult::cpu_s).mean, 2) << " |\n";
        }
    md << "\n";
}

}  // namespace

BenchContext collectContext(const BenchSpec& spec, const BenchOptions& options) {
    BenchContext c;
    c.command_line = options.command_line;
    c.commit = options.commit;
    if (c.commit.empty()) {
        const std::string dir = fs::path(spec.path).parent_path().string();
        std::string quoted = "'";
        for (char ch : dir) quoted += (ch == '\'') ? std::string("'\\''") : std::string(1, ch);
        quoted += "'";
        c.commit = runCommand("git -C " + quoted + " rev-parse HEAD 2>/dev/null");
        if (!c.commit.empty() &&
            !runCommand("git -C " + quoted + " status --porcelain --untracked-files=no 2>/dev/null")
                 .empty())
            c.commit += " (with uncommitted changes)";
    }
    c.nproc = std::thread::hardware_concurrency();
    std::ifstream cpu("/proc/cpuinfo");
    for (std::string line; std::getline(cpu, line);)
        if (line.rfind("model name", 0) == 0) {
            const auto colon = line.find(':');
            if (colon != std::string::npos) c.cpu_model = line.substr(colon + 2);
            break;
        }
    const std::time_t now = std::time(nullptr);
    char buf[32];
    std::tm tm{};
    gmtime_r(&now, &tm);
    std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
    c.date = buf;
    return c;
}

std::string resultsCsv(const std::vector<RunResult>& results) {
    std::ostringstream csv;
    csv << "dataset,label,filter,particles,seed,status,exit_code";
    for (const auto& m : metrics()) csv << "," << m.column;
    csv << ",error\n";
    for (const auto& r : results) {
        csv << csvQuote(r.dataset) << "," << csvQuote(r.label) << "," << csvQuote(r.filter) << ","
            << r.particles << "," << r.seed << "," << (r.ok ? "ok" : "failed") << ","
            << r.exit_code;
        for (const auto& m : metrics()) {
            csv << ",";
            const double v = r.*(m.field);
            if (std::isfinite(v)) csv << formatNumber(v);
        }
        csv << "," << (r.error.empty() ? std::string() : csvQuote(r.error)) << "\n";
    }
    return csv.str();
}

std::string reportMarkdown(const BenchSpec& spec, const BenchContext& context,
                           const std::vector<RunResult>& results) {
    std::ostringstream md;
    std::size_t ok = 0, unfinished = 0;
    for (const auto& r : results) {
        ok += r.ok;
        unfinished += !r.ok && r.error == "not finished";
    }
    md << "# Bench `" << spec.name << "`\n\n";
    if (!spec.description.empty()) md << spec.description << "\n\n";
    md << "- command: `" << context.command_line << "`\n";
    md << "- spec: `" << fs::path(spec.path).filename().string() << "`\n";
    md << "- git commit: " << (context.commit.empty() ? "unknown" : context.commit) << "\n";
    md << "- machine: " << context.nproc << " CPUs, "
       << (context.cpu_model.empty() ? "unknown model" : context.cpu_model) << "\n";
    md << "- date: " << context.date << "\n";
    md << "- runs: " << results.size() << " (" << ok << " ok, " << results.size() - ok - unfinished
       << " failed";
    if (unfinished) md << ", " << unfinished << " NOT FINISHED: partial results";
    md << "), bench wall time " << fixed(context.wall_seconds, 0) << " s\n";
    md << "- seeds: ";
    for (std::size_t i = 0; i < spec.seeds.size(); ++i) md << (i ? ", " : "") << spec.seeds[i];
    md << "\n\nCells are the mean ± the half width of the 95 % Student-t interval over the seeds "
          "that finished (mean alone with one seed). Map quality: the estimated map is moved into "
          "the ground-truth frame with the ATE alignment; precision/recall count occupied cells "
          "matched within one cell; false-occupied is the share of ground-truth free cells (more "
          "than one cell from a wall) the estimate marks occupied.\n\n";
    if (!spec.notes.empty()) md << spec.notes << "\n\n";

    for (const auto& d : spec.datasets) {
        md << "## " << d.name << "\n\n### Robustness\n\n";
        if (anyFinite(results, d.name, &RunResult::ate_rmse))
            robustnessTable(md, spec, results, d.name);
        md << "### Accuracy\n\n";
        table(md, spec, results, d.name,
              {"ate_rmse_m", "local_trans_m", "local_rot_deg", "loop_trans_m", "loop_rot_deg",
               "map_precision", "map_recall", "map_false_occupied"});
        md << "### Cost and filter behaviour\n\n";
        table(md, spec, results, d.name,
              {"wall_s", "cpu_s", "peak_rss_mb", "ms_per_scan", "resampling_count", "ga_rounds",
               "distinct_ancestors_mean", "n_eff_mean", "alpha_mean"});
        if (spec.target) {
            const Metric* m = findMetric(spec.target->metric);
            md << "### Fewest particles reaching " << spec.target->metric
               << (spec.target->higher_is_better ? " >= " : " <= ")
               << fixed(spec.target->threshold, 3) << " (mean over seeds)\n\n";
            if (!m) {
                md << "Unknown metric `" << spec.target->metric << "`.\n\n";
            } else {
                md << "| filter | fewest N | " << m->title
                   << " | wall (s) |\n|---|---:|---:|---:|\n";
                const auto groups = groupRuns(results);
                for (const auto& f : spec.filters) {
                    std::string cells = "| " + f.label + " | not reached | - | - |";
                    for (std::size_t n : sortedParticles(spec)) {
                        const auto it = groups.find({d.name, f.label, n});
                        if (it == groups.end()) continue;
                        const Interval v = metricInterval(it->second, m->field);
                        if (v.n == 0) continue;
                        const bool meets = spec.target->higher_is_better
                                               ? v.mean >= spec.target->threshold
                                               : v.mean <= spec.target->threshold;
                        if (!meets) continue;
                        cells = "| " + f.label + " | " + std::to_string(n) + " | " +
                                fixed(v.mean, m->digits) + " | " +
                                cellText(metricInterval(it->second, &RunResult::wall_s), 2) + " |";
                        break;
                    }
                    md << cells << "\n";
                }
                md << "\n";
            }
        }
        md << "Plots: `plots/" << d.name << "-ate.png`, `plots/" << d.name << "-time.png`, `plots/"
           << d.name << "-neff.png`, `plots/" << d.name << "-alpha.png`.\n\n";
    }

    bool header = false;
    for (const auto& r : results) {
        if (r.ok || r.error == "not finished") continue;
        if (!header) {
            md << "## Failed runs\n\n";
            header = true;
        }
        std::string err = r.error;
        std::replace(err.begin(), err.end(), '\n', ' ');
        std::replace(err.begin(), err.end(), '`', '\'');
        if (err.size() > 400) err = "..." + err.substr(err.size() - 400);
        md << "- " << r.dataset << " / " << r.label << " / N" << r.particles << " / s" << r.seed
           << ": exit " << r.exit_code << ": `" << err << "`\n";
    }
    return md.str();
}

void writePartialOutputs(const BenchSpec& spec, const BenchContext& context,
                         const std::vector<RunResult>& results, const std::string& out_dir) {
    // Written beside and renamed, so a reader never sees half a file.
    auto write = [](const fs::path& p, const std::string& text) {
        const fs::path tmp = p.string() + ".tmp";
        {
            std::ofstream f(tmp, std::ios::binary);
            f << text;
            if (!f) throw IoError(tmp.string() + ": cannot write");
        }
        fs::rename(tmp, p);
    };
    fs::create_directories(out_dir);
    write(fs::path(out_dir) / "results.csv", resultsCsv(results));
    write(fs::path(out_dir) / "report.md", reportMarkdown(spec, context, results));
}

void writeBenchOutputs(const BenchSpec& spec, const BenchContext& context,
                       const std::vector<RunResult>& results, const std::string& out_dir) {
    writePartialOutputs(spec, context, results, out_dir);
    const fs::path plots = fs::path(out_dir) / "plots";
    fs::create_directories(plots);
    writePlots(spec, results, plots.string());
}

}  // namespace rbpf::bench
