// `rbpf live`: a headless live mapping session, live::startLiveRun (Kobuki + lidar, or the
// simulated robot, recording live.rawlog as Steps arrive) driven to its end; Session::finish
// writes the `rbpf map` output folder plus live.json and, when simulated, ground-truth.txt.
#include "Args.h"
#include "Commands.h"
#include "ProgressLine.h"

#include <rbpf/core/Errors.h>
#include <rbpf/live/LiveConfig.h>
#include <rbpf/live/LiveRun.h>
#include <rbpf/live/LiveSession.h>
#include <rbpf/plugin/FilterRegistry.h>

#include <csignal>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace rbpf::cli {

namespace {

constexpr const char* kLiveUsage =
    "usage: rbpf live [CONFIG.yaml] --out DIR [--simulated] [--duration S] [--filter F]\n"
    "                 [--particles N] [--seed S] [--set key=value]... [--plugin-path DIR]...\n"
    "                 [--drop-at S] [--quiet]\n"
    "  --simulated   the simulated robot (lab world, a closed tour); no CONFIG needed\n"
    "  --duration S  stop after S seconds (default: Ctrl-C, or the end of the simulated tour)\n"
    "  --drop-at S   simulated only: pull both cables at S s (TCP drop, pty closed for 1 s)\n";

volatile std::sig_atomic_t g_interrupted = 0;
extern "C" void onInterrupt(int) { g_interrupted = 1; }

live::LiveConfig buildConfig(const Args& args) {
    live::LiveConfig c;
    if (args.positional().size() > 1)
        throw ConfigError(std::string("expected at most one CONFIG.yaml\n") + kLiveUsage);
    if (!args.positional().empty()) c.applyYamlFile(args.positional()[0]);
    if (args.flag("simulated")) c.simulated = true;
    if (args.positional().empty() && !c.simulated)
        throw ConfigError(std::string("expected CONFIG.yaml, or --simulated\n") + kLiveUsage);
    if (const auto d = args.real("duration")) {
        if (*d < 0) throw ConfigError("option --duration: must be >= 0");
        c.duration_s = *d;
    }
    if (const auto f = args.value("filter")) c.map.filter = *f;
    if (const auto n = args.integer("particles")) {
        if (*n < 1) throw ConfigError("option --particles: must be at least 1");
        c.map.particles = static_cast<std::size_t>(*n);
    }
    if (const auto s = args.integer("seed")) {
        if (*s < 0) throw ConfigError("option --seed: must be >= 0");
        c.map.seed = static_cast<std::uint64_t>(*s);
    }
    for (const auto& kv : args.values("set")) c.map.applySet(kv);
    return c;
}

}  // namespace

int runLive(const std::vector<std::string>& argv) {
    const Args args(
        argv, {"out", "filter", "particles", "seed", "set", "plugin-path", "duration", "drop-at"},
        {"simulated", "quiet", "help"});
    if (args.flag("help")) {
        std::fputs(kLiveUsage, stdout);
        return 0;
    }
    live::LiveConfig config = buildConfig(args);
    const auto out = args.value("out");
    if (!out) throw ConfigError(std::string("missing --out DIR\n") + kLiveUsage);
    const double drop_at = args.real("drop-at").value_or(0.0);
    if (drop_at > 0 && !config.simulated)
        throw ConfigError("option --drop-at: only with the simulated robot");
    const bool quiet = args.flag("quiet");

    // Ctrl-C from here on ends the session cleanly (outputs saved), even while connecting.
    g_interrupted = 0;
    struct sigaction sa {};
    sa.sa_handler = onInterrupt;
    sigemptyset(&sa.sa_mask);
    struct sigaction old_int {
    }, old_term{};
    sigaction(SIGINT, &sa, &old_int);
    sigaction(SIGTERM, &sa, &old_term);

    const auto registry = std::make_shared<const plugin::FilterRegistry>(
        plugin::FilterRegistry::discover(args.values("plugin-path")));
    if (!quiet)
        for (const auto& d : registry->diagnostics())
            std::fprintf(stderr, "rbpf live: warning: %s\n", d.message.c_str());
    live::LiveRunOptions options;
    options.interrupted = [] { return g_interrupted != 0; };
    options.drop_at = drop_at;
    const auto session = live::startLiveRun(config, *out, registry, {}, options);
    auto& run = static_cast<live::LiveRun&>(*session->extension());

    ProgressLine progress(!quiet);
    while (const auto stats = session->step())
        progress.update(session->processed(), -1.0, stats->n_eff, stats->particles);
    progress.finish();
    session->finish(*out);
    sigaction(SIGINT, &old_int, nullptr);
    sigaction(SIGTERM, &old_term, nullptr);

    if (!quiet) {
        const live::LiveFigures& f = run.figures();
        const auto ss = run.live().sourceStats();
        const auto ls = run.live().lidar().status();
        const auto ks = run.live().base().status();
        std::fprintf(stderr,
                     "rbpf live: %s; %zu scans received, %zu recorded, %zu mapped in %.1f s with "
                     "%s, %zu particles; real-time factor %.2f; latency mean %.1f ms, p95 %.1f "
                     "ms (map updates: %zu, p95 %.1f ms); lidar lost %llu reconnected %llu, kobuki "
                     "lost %llu reconnected %llu\n",
                     session->stopReason().c_str(), static_cast<std::size_t>(ss.scans_received),
                     static_cast<std::size_t>(ss.steps_recorded), f.steps,
                     session->elapsedSeconds(), config.map.filter.c_str(), config.map.particles,
                     f.real_time_factor, f.latency_mean_ms, f.latency_p95_ms, f.map_updates,
                     f.update_p95_ms, static_cast<unsigned long long>(ls.lost_count),
                     static_cast<unsigned long long>(ls.reconnects),
                     static_cast<unsigned long long>(ks.lost_count),
                     static_cast<unsigned long long>(ks.reconnects));
    }
    std::printf("%s\n", (std::filesystem::path(*out) / "map.png").string().c_str());
    return 0;
}

}  // namespace rbpf::cli
