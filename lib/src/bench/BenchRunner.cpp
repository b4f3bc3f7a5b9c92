#include "PeerRun.h"
#include "ReportJson.h"

#include <rbpf/bench/BenchRunner.h>
#include <rbpf/bench/MapQuality.h>
#include <rbpf/core/Errors.h>
#include <rbpf/eval/EvalReport.h>

#include <fcntl.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstring>
#include <deque>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <thread>

extern char** environ;

namespace rbpf::bench {

namespace fs = std::filesystem;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string readAll(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw IoError(path + ": cannot open");
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

// Starts `args` (args[0] is the executable) with stdout and stderr redirected into files.
pid_t spawn(const std::vector<std::string>& args, const std::string& out_file,
            const std::string& err_file) {
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
    posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, out_file.c_str(),
                                     O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, err_file.c_str(),
                                     O_WRONLY | O_CREAT | O_TRUNC, 0644);
    std::vector<char*> argv;
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    // The run inherits the bench's signal mask: with SIGINT and SIGTERM blocked (an interrupted
    // bench), a signal sent while the run is still starting waits for `rbpf map` to take it
    // between steps instead of killing it before it could write anything.
    pid_t pid = -1;
    // A bare program name (a peer's, e.g. rbpf-slam) is looked up in PATH.
    const bool bare = args[0].find('/') == std::string::npos;
    const int rc =
        (bare ? posix_spawnp : posix_spawn)(&pid, argv[0], &actions, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    if (rc != 0)
        throw IoError(args[0] + ": cannot start process: " + std::string(std::strerror(rc)));
    return pid;
}

int exitCode(int status) {
    if (WIFEXITED(status)) return WEXITSTATUS(status);
    if (WIFSIGNALED(status)) return 128 + WTERMSIG(status);
    return -1;
}

std::string signalText(int signal) {
    std::string text = "killed by signal " + std::to_string(signal) + " (" + strsignal(signal);
    // What sends SIGKILL to a run unasked is usually the kernel's out-of-memory killer.
    if (signal == SIGKILL) text += "; the kernel's out-of-memory killer sends it, see dmesg";
    return text + ")";
}

std::string joinCommand(const std::vector<std::string>& args) {
    std::string out;
    for (const auto& a : args) {
        if (!out.empty()) out += ' ';
        const bool plain = a.find_first_of(" '\"\\$*?;&|<>()") == std::string::npos && !a.empty();
        if (plain) {
            out += a;
        } else {
            out += '\'';
            for (char c : a) out += (c == '\'') ? std::string("'\\''") : std::string(1, c);
            out += '\'';
        }
    }
    return out;
}

// Runs `args` to its end (stdout and stderr into the files); its exit code as exitCode() gives it.
int runToEnd(const std::vector<std::string>& args, const std::string& out_file,
             const std::string& err_file) {
    const pid_t pid = spawn(args, out_file, err_file);
    int status = 0;
    while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
    return exitCode(status);
}

struct Job {
    std::size_t index;  ///< into the results
    const DatasetSpec* dataset;
    std::vector<std::string> args;
    bool peer = false;        ///< args run a peer's program, not rbpf map
    std::string peer_config;  ///< a peer's filled configuration, written into its folder
};

struct Running {
    pid_t pid;
    Job job;
    std::chrono::steady_clock::time_point start;
};

// The dataset's log as sensory frames, for peers (rbpf-slam reads only those): made anew by
// every bench, as the exact-odometry copies are. Returns the failure text or "".
std::string convertForPeers(const DatasetSpec& d, const std::string& frames,
                            const BenchOptions& options) {
    fs::create_directories(fs::path(frames).parent_path());
    const std::vector<std::string> args{options.exe, "convert", d.log, frames, "--format", "sf"};
    const std::string err = frames + "-stderr.txt";
    const int code = runToEnd(args, frames + "-stdout.txt", err);
    if (code == 0 && fs::exists(frames)) return {};
    return "rbpf convert for the peers failed (exit " + std::to_string(code) +
           "): " + fileTail(err);
}

// Generates one dataset, synchronously: a simulated world (kept once made), or a recorded log
// with the reference as its odometry (always remade: a copy cut short would look whole).
// Returns the failure text or "".
std::string generate(const DatasetSpec& d, const BenchOptions& options) {
    const fs::path dir = fs::path(d.log).parent_path();
    if (d.simulated && fs::exists(dir / "sim.yaml") && fs::exists(d.log) && fs::exists(d.truth_map))
        return {};
    fs::create_directories(dir);
    const std::string tool = d.simulated ? "sim" : "convert";
    std::vector<std::string> args{options.exe, tool};
    if (d.simulated) {
        args.insert(args.end(), d.sim_args.begin(), d.sim_args.end());
        args.insert(args.end(), {"--out", dir.string()});
    } else {
        args.insert(args.end(), {d.source_log, d.log, "--odometry-from", d.reference});
    }
    {
        std::ofstream cmd(dir / "command.txt");
        cmd << joinCommand(args) << "\n";
    }
    const std::string err = (dir / (tool + "-stderr.txt")).string();
    const int code = runToEnd(args, (dir / (tool + "-stdout.txt")).string(), err);
    if (code == 0 && fs::exists(d.log)) return {};
    if (d.simulated) fs::remove(dir / "sim.yaml");
    return "rbpf " + tool + " failed (exit " + std::to_string(code) + "): " + fileTail(err);
}

// ATE and relative errors against the dataset's reference; map quality when `with_map` and
// the dataset has a truth map.
void scoreTrajectory(RunResult& run, const DatasetSpec& dataset, bool with_map) {
    if (!dataset.reference.empty()) {
        std::vector<std::string> rel;
        if (!dataset.local_relations.empty()) rel.push_back(dataset.local_relations);
        if (!dataset.loop_relations.empty()) rel.push_back(dataset.loop_relations);
        const auto ev = eval::evaluateFiles((fs::path(run.dir) / "trajectory.txt").string(),
                                            dataset.reference, rel);
        run.ate_rmse = ev.ate.rmse;
        std::size_t k = 0;
        if (!dataset.local_relations.empty() && k < ev.relations.size()) {
            run.local_trans_m = ev.relations[k].error.translation_mean;
            run.local_rot_deg = ev.relations[k].error.rotation_mean_deg;
            ++k;
        }
        if (!dataset.loop_relations.empty() && k < ev.relations.size()) {
            run.loop_trans_m = ev.relations[k].error.translation_mean;
            run.loop_rot_deg = ev.relations[k].error.rotation_mean_deg;
        }
        if (with_map && !dataset.truth_map.empty()) {
            const auto q = compareMaps(readMapYaml((fs::path(run.dir) / "map.yaml").string()),
                                       readMapYaml(dataset.truth_map), ev.ate.alignment, 1);
            run.map_precision = q.precision;
            run.map_recall = q.recall;
            run.map_f1 = q.f1;
            run.map_false_occupied = q.false_occupied_rate;
        }
    }
}

}  // namespace

RunResult::RunResult()
    : ate_rmse(kNaN),
      local_trans_m(kNaN),
      local_rot_deg(kNaN),
      loop_trans_m(kNaN),
      loop_rot_deg(kNaN),
      map_precision(kNaN),
      map_recall(kNaN),
      map_f1(kNaN),
      map_false_occupied(kNaN),
      wall_s(kNaN),
      cpu_s(kNaN),
      peak_rss_mb(kNaN),
      ms_per_scan(kNaN),
      resampling_count(kNaN),
      ga_rounds(kNaN),
      distinct_ancestors_mean(kNaN),
      n_eff_mean(kNaN),
      alpha_mean(kNaN) {}

std::string fileTail(const std::string& path, std::size_t max_bytes) {
    std::string text;
    try {
        text = readAll(path);
    } catch (const IoError&) {
        return {};
    }
    if (text.size() > max_bytes) {
        text = text.substr(text.size() - max_bytes);
        const auto nl = text.find('\n');
        if (nl != std::string::npos && nl + 1 < text.size()) text = text.substr(nl + 1);
    }
    // Progress lines use '\r'; keep the text after the last one on each line.
    std::string out;
    std::istringstream lines(text);
    for (std::string line; std::getline(lines, line);) {
        const auto cr = line.find_last_of('\r');
        if (cr != std::string::npos) line = line.substr(cr + 1);
        if (line.empty()) continue;
        if (!out.empty()) out += '\n';
        out += line;
    }
    return out;
}

void scoreRun(RunResult& run, const DatasetSpec& dataset) {
    try {
        const std::string report_path = (fs::path(run.dir) / "report.json").string();
        const nlohmann::json report = readReportJson(report_path);
        run.wall_s = numberAt(report, {"totals", "wall_seconds"});
        run.cpu_s = numberAt(report, {"totals", "cpu_seconds"});
        run.peak_rss_mb = numberAt(report, {"totals", "peak_rss_bytes"}) / (1024.0 * 1024.0);
        run.ms_per_scan = numberAt(report, {"totals", "ms_per_step_mean"});
        run.resampling_count = numberAt(report, {"totals", "resampling_count"});
        // Figures a filter reports by name (annealed-ga's GA rounds; NaN for other filters).
        run.ga_rounds = numberAt(report, {"totals", "diagnostics", "ga_round"});
        double anc = 0, neff = 0, alpha = 0;
        std::size_t n_anc = 0, n_neff = 0, n_alpha = 0;
        const auto steps = report.find("steps");
        if (steps != report.end() && steps->is_array())
            for (const auto& s : *steps) {
                const double d = numberAt(s, {"distinct_ancestors"});
                if (std::isfinite(d)) anc += d, ++n_anc;
                const double e = numberAt(s, {"n_eff"});
                if (std::isfinite(e)) neff += e, ++n_neff;
                const double a = numberAt(s, {"diagnostics", "alpha_mean"});
                if (std::isfinite(a)) alpha += a, ++n_alpha;
            }
        if (n_anc) run.distinct_ancestors_mean = anc / static_cast<double>(n_anc);
        if (n_neff) run.n_eff_mean = neff / static_cast<double>(n_neff);
        if (n_alpha) run.alpha_mean = alpha / static_cast<double>(n_alpha);

        scoreTrajectory(run, dataset, true);
        run.ok = true;
    } catch (const std::exception& e) {
        run.ok = false;
        run.error = std::string("scoring failed: ") + e.what();
    }
}

void scorePeerRun(RunResult& run, const DatasetSpec& dataset) {
    try {
        const nlohmann::json figures = readReportJson((fs::path(run.dir) / "peer.json").string());
        run.wall_s = numberAt(figures, {"totals", "wall_seconds"});
        run.cpu_s = numberAt(figures, {"totals", "cpu_seconds"});
        run.peak_rss_mb = numberAt(figures, {"totals", "peak_rss_bytes"}) / (1024.0 * 1024.0);
        run.ms_per_scan = convertPeerOutput((fs::path(run.dir) / "output").string(),
                                            (fs::path(run.dir) / "trajectory.txt").string());
        scoreTrajectory(run, dataset, false);
        run.ok = true;
    } catch (const std::exception& e) {
        run.ok = false;
        run.error = std::string("scoring failed: ") + e.what();
    }
}

std::vector<RunResult> runBenchmark(const BenchSpec& spec, const BenchOptions& options,
                                    const ProgressFn& progress, const RunFinishedFn& on_finished) {
    std::error_code ec;
    fs::create_directories(options.out_dir, ec);
    if (ec) throw IoError(options.out_dir + ": cannot create: " + ec.message());

    std::vector<std::string> dataset_error(spec.datasets.size());
    for (std::size_t i = 0; i < spec.datasets.size(); ++i)
        if ((spec.datasets[i].simulated || spec.datasets[i].reference_odometry) &&
            !options.rescore_only)
            dataset_error[i] = generate(spec.datasets[i], options);
    // Peers read the logs as sensory frames, converted once per bench.
    const bool with_peers = std::any_of(spec.filters.begin(), spec.filters.end(),
                                        [](const FilterSpec& f) { return !f.peer.empty(); });
    std::vector<std::string> frames(spec.datasets.size()), frames_error(spec.datasets.size());
    for (std::size_t i = 0; i < spec.datasets.size() && with_peers; ++i) {
        frames[i] = (fs::absolute(options.out_dir) / "datasets" / spec.datasets[i].name /
                     "peer-frames.rawlog")
                        .string();
        if (dataset_error[i].empty() && !options.rescore_only)
            frames_error[i] = convertForPeers(spec.datasets[i], frames[i], options);
    }
    std::vector<std::string> peer_templates(spec.filters.size());
    for (std::size_t fi = 0; fi < spec.filters.size(); ++fi)
        if (!spec.filters[fi].peer.empty())
            peer_templates[fi] = readAll(spec.filters[fi].peer_config);

    std::vector<RunResult> results;
    std::deque<Job> pending;
    // Seeds outermost: an interrupted bench has every cell with its first seeds.
    for (std::uint64_t seed : spec.seeds)
        for (std::size_t di = 0; di < spec.datasets.size(); ++di) {
            const auto& d = spec.datasets[di];
            for (std::size_t fi = 0; fi < spec.filters.size(); ++fi)
                for (std::size_t n : spec.particles) {
                    const FilterSpec& f = spec.filters[fi];
                    RunResult r;
                    r.dataset = d.name;
                    r.label = f.label;
                    r.filter = f.filter;
                    r.particles = n;
                    r.seed = seed;
                    r.dir = (fs::absolute(options.out_dir) / "runs" / d.name / f.label /
                             ("N" + std::to_string(n)) / ("s" + std::to_string(seed)))
                                .string();
                    r.error = "not finished";
                    const std::string& error = f.peer.empty() || !dataset_error[di].empty()
                                                   ? dataset_error[di]
                                                   : frames_error[di];
                    if (!error.empty()) {
                        r.error = error;
                        results.push_back(r);
                        continue;
                    }
                    if (!f.peer.empty()) {
                        const std::string config = (fs::path(r.dir) / "peer.ini").string();
                        Job job{results.size(),
                                &d,
                                {f.peer, config, frames[di]},
                                true,
                                fillPeerConfig(peer_templates[fi], n, seed,
                                               (fs::path(r.dir) / "output").string())};
                        results.push_back(r);
                        pending.push_back(std::move(job));
                        continue;
                    }
                    Job job{results.size(),
                            &d,
                            {options.exe, "map", d.log, "--out", r.dir, "--filter", f.filter,
                             "--particles", std::to_string(n), "--seed", std::to_string(seed)},
                            false,
                            {}};
                    for (const auto& [k, v] : f.params) {
                        job.args.push_back("--set");
                        job.args.push_back(k + "=" + v);
                    }
                    job.args.insert(job.args.end(), spec.map_args.begin(), spec.map_args.end());
                    job.args.push_back("--quiet");
                    results.push_back(r);
                    pending.push_back(std::move(job));
                }
        }

    if (options.rescore_only) {
        for (const Job& job : pending) {
            RunResult& r = results[job.index];
            if (!fs::exists(fs::path(r.dir) / (job.peer ? "peer.json" : "report.json"))) continue;
            r.error.clear();
            r.exit_code = 0;
            job.peer ? scorePeerRun(r, *job.dataset) : scoreRun(r, *job.dataset);
        }
        return results;
    }
    const std::size_t total = results.size();
    std::size_t done = total - pending.size();
    std::vector<Running> running;
    const std::size_t jobs = std::max<std::size_t>(1, options.jobs);
    if (progress) progress(done, total, 0);
    bool stopping = false;
    while (!pending.empty() || !running.empty()) {
        if (!stopping && options.interrupted && options.interrupted()) {
            stopping = true;
            for (const Job& job : pending)
                results[job.index].error = "not run: the bench was interrupted";
            pending.clear();
            for (const Running& run : running) ::kill(run.pid, SIGTERM);
        }
        while (!pending.empty() && running.size() < jobs) {
            Job job = std::move(pending.front());
            pending.pop_front();
            RunResult& r = results[job.index];
            fs::create_directories(r.dir, ec);
            {
                std::ofstream cmd(fs::path(r.dir) / "command.txt");
                cmd << joinCommand(job.args) << "\n";
            }
            if (job.peer) {
                fs::create_directories(fs::path(r.dir) / "output", ec);
                std::ofstream(job.args[1]) << job.peer_config;
            }
            pid_t pid = -1;
            try {
                pid = spawn(job.args, (fs::path(r.dir) / "stdout.txt").string(),
                            (fs::path(r.dir) / "stderr.txt").string());
            } catch (const IoError& e) {
                if (!job.peer) throw;
                // A peer that is not installed fails its rows; the filters' runs go on.
                r.error = std::string(e.what()) +
                          (job.args[0] == "rbpf-slam" ? " (Debian's mrpt-apps has it)" : "");
                ++done;
                if (on_finished) on_finished(results);
                continue;
            }
            running.push_back({pid, std::move(job), std::chrono::steady_clock::now()});
        }
        bool reaped = false;
        for (std::size_t i = 0; i < running.size();) {
            int status = 0;
            struct rusage usage {};
            const pid_t got = wait4(running[i].pid, &status, WNOHANG, &usage);
            if (got == 0 || (got < 0 && errno == EINTR)) {
                ++i;
                continue;
            }
            const Job& job = running[i].job;
            RunResult& r = results[job.index];
            r.exit_code = got < 0 ? -1 : exitCode(status);
            r.error.clear();
            if (r.exit_code == 0 && job.peer) {
                // A peer writes no report.json: what it cost is measured here, as rbpf map
                // measures itself (CPU of user and system, the peak resident set).
                const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() -
                                                                  running[i].start)
                                        .count();
                const auto seconds = [](const timeval& t) {
                    return static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_usec);
                };
                try {
                    writePeerFigures(r.dir, wall, seconds(usage.ru_utime) + seconds(usage.ru_stime),
                                     1024.0 * static_cast<double>(usage.ru_maxrss));
                    scorePeerRun(r, *job.dataset);
                } catch (const std::exception& e) {
                    r.ok = false;
                    r.error = e.what();
                }
            } else if (r.exit_code == 0) {
                scoreRun(r, *job.dataset);
            } else if (r.exit_code == 4 && stopping) {
                r.ok = false;
                r.error = "interrupted with the bench (the scans it mapped are in its folder)";
            } else {
                r.ok = false;
                r.error = fileTail((fs::path(r.dir) / "stderr.txt").string());
                if (got >= 0 && WIFSIGNALED(status)) {
                    const std::string why = signalText(WTERMSIG(status));
                    r.error = r.error.empty() ? why : why + "; " + r.error;
                }
            }
            running.erase(running.begin() + static_cast<std::ptrdiff_t>(i));
            ++done;
            reaped = true;
            if (on_finished) on_finished(results);
        }
        if (progress) progress(done, total, running.size());
        if (!reaped) std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
    return results;
}

}  // namespace rbpf::bench
