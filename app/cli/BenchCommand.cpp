#include "Args.h"
#include "Commands.h"
#include "StopSignals.h"

#include <rbpf/bench/BenchReport.h>
#include <rbpf/bench/BenchRunner.h>
#include <rbpf/bench/BenchSpec.h>
#include <rbpf/core/Errors.h>

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <string>

namespace rbpf::cli {

namespace {

constexpr const char* kBenchUsage =
    "usage: rbpf bench SPEC.yaml --out DIR [-j N] [--quiet] [--datasets DIR] [--commit SHA]\n"
    "                  [--rescore]\n"
    "  runs every dataset x filter x particles x seed of SPEC as a separate `rbpf map` process\n"
    "  (at most N at once) into DIR/runs/<dataset>/<label>/N<n>/s<seed>/; writes DIR/results.csv,\n"
    "  DIR/report.md (mean and 95 % t-interval over seeds) and DIR/plots/*.png\n"
    "  --rescore: run nothing; score the run folders already in DIR and rewrite the outputs\n";

// The executable to spawn for the runs: the `rbpf` beside this tool (<prefix>/bin/rbpf for
// <prefix>/libexec/rbpf-lab), which hands each command to the tool that runs it.
std::string rbpfExe() {
    std::error_code ec;
    const auto self = std::filesystem::read_symlink("/proc/self/exe", ec);
    if (ec) throw RuntimeError("cannot resolve /proc/self/exe: " + ec.message());
    const auto front = self.parent_path().parent_path() / "bin" / "rbpf";
    if (!std::filesystem::is_regular_file(front, ec))
        throw RuntimeError(front.string() + ": not found (rbpf bench runs `rbpf map` through it)");
    return front.string();
}

std::string quoteArg(const std::string& a) {
    if (!a.empty() && a.find_first_of(" '\"\\$*?;&|<>()") == std::string::npos) return a;
    std::string q = "'";
    for (char c : a) q += (c == '\'') ? std::string("'\\''") : std::string(1, c);
    return q + "'";
}

// done/total, running, ETA from the mean time per finished run; a terminal only, ~4 Hz.
class BenchProgress {
   public:
    explicit BenchProgress(bool enabled)
        : enabled_(enabled && isatty(STDERR_FILENO)), start_(std::chrono::steady_clock::now()) {}
    void update(std::size_t done, std::size_t total, std::size_t running) {
        if (!enabled_) return;
        const auto now = std::chrono::steady_clock::now();
        if (drawn_ && done == last_done_ && now - last_ < std::chrono::milliseconds(250)) return;
        last_ = now;
        last_done_ = done;
        const double elapsed = std::chrono::duration<double>(now - start_).count();
        char eta[32] = "--:--";
        if (done > 0 && done < total) {
            const long s = std::lround(elapsed / static_cast<double>(done) *
                                       static_cast<double>(total - done));
            std::snprintf(eta, sizeof eta, "%ld:%02ld", s / 60, s % 60);
        } else if (done == total) {
            std::snprintf(eta, sizeof eta, "0:00");
        }
        const int width = 30;
        const int filled = total ? static_cast<int>(width * done / total) : width;
        std::string bar(static_cast<std::size_t>(filled), '#');
        bar.append(static_cast<std::size_t>(width - filled), '.');
        std::fprintf(stderr, "\r\033[K[%s] %zu/%zu runs  %zu running  ETA %s", bar.c_str(), done,
                     total, running, eta);
        std::fflush(stderr);
        drawn_ = true;
    }
    void finish() {
        if (enabled_ && drawn_) std::fputs("\r\033[K", stderr);
    }

   private:
    bool enabled_;
    bool drawn_ = false;
    std::size_t last_done_ = 0;
    std::chrono::steady_clock::time_point start_, last_;
};

}  // namespace

int runBench(const std::vector<std::string>& argv) {
    // -j N and -jN as --jobs.
    std::vector<std::string> args_in;
    for (const auto& a : argv) {
        if (a == "-j")
            args_in.push_back("--jobs");
        else if (a.rfind("-j", 0) == 0 && a.size() > 2 && a[2] != '-')
            args_in.push_back("--jobs=" + a.substr(2));
        else
            args_in.push_back(a);
    }
    const Args args(args_in, {"out", "jobs", "datasets", "commit"}, {"quiet", "rescore", "help"});
    if (args.flag("help")) {
        std::fputs(kBenchUsage, stdout);
        return 0;
    }
    if (args.positional().size() != 1)
        throw ConfigError(std::string("expected one SPEC.yaml\n") + kBenchUsage);
    const auto out = args.value("out");
    if (!out) throw ConfigError(std::string("missing --out DIR\n") + kBenchUsage);
    bench::BenchOptions options;
    options.out_dir = std::filesystem::absolute(*out).string();
    options.exe = rbpfExe();
    if (const auto j = args.integer("jobs")) {
        if (*j < 1) throw ConfigError("option --jobs: must be at least 1");
        options.jobs = static_cast<std::size_t>(*j);
    }
    if (const auto d = args.value("datasets")) options.datasets_dir = *d;
    if (const auto c = args.value("commit")) options.commit = *c;
    options.rescore_only = args.flag("rescore");
    options.command_line = "rbpf bench";
    for (const auto& a : argv) options.command_line += " " + quoteArg(a);

    bench::BenchSpec spec = bench::loadBenchSpec(args.positional().front());
    bench::resolveDatasets(spec, options.out_dir, options.datasets_dir);
    bench::BenchContext context = bench::collectContext(spec, options);

    // SIGINT or SIGTERM: no new run starts, the running ones write what they mapped, and the
    // report is written for the runs that finished (exit 4); a second signal ends the bench.
    StopSignals stop;
    options.interrupted = [&stop] { return stop.taken() != 0; };

    const bool quiet = args.flag("quiet");
    BenchProgress progress(!quiet);
    const auto start = std::chrono::steady_clock::now();
    const auto results = bench::runBenchmark(
        spec, options,
        [&](std::size_t done, std::size_t total, std::size_t running) {
            progress.update(done, total, running);
        },
        [&](const std::vector<bench::RunResult>& so_far) {
            // Keep the finished runs on disk so an interrupted bench still has its numbers.
            context.wall_seconds =
                std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
            bench::writePartialOutputs(spec, context, so_far, options.out_dir);
        });
    progress.finish();
    context.wall_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    bench::writeBenchOutputs(spec, context, results, options.out_dir);

    const bool interrupted = stop.received() != 0;
    stop.release();
    std::size_t failed = 0, finished = 0;
    for (const auto& r : results) {
        failed += !r.ok;
        finished += r.ok;
    }
    if (interrupted) {
        std::fprintf(stderr,
                     "rbpf bench: interrupted: %zu of %zu runs finished; wrote %s/report.md\n",
                     finished, results.size(), options.out_dir.c_str());
        return 4;
    }
    if (!quiet)
        std::fprintf(stderr, "rbpf bench: %zu runs, %zu failed, %.0f s; wrote %s/report.md\n",
                     results.size(), failed, context.wall_seconds, options.out_dir.c_str());
    return 0;
}

}  // namespace rbpf::cli
