#include "Args.h"
#include "Commands.h"
#include "ProgressLine.h"
#include "StopSignals.h"

#include <rbpf/core/Errors.h>
#include <rbpf/eval/TrajectoryIO.h>
#include <rbpf/plugin/FilterRegistry.h>
#include <rbpf/run/MapConfig.h>
#include <rbpf/run/Session.h>

#include <csignal>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

namespace rbpf::cli {

namespace {

constexpr const char* kMapUsage =
    "usage: rbpf map INPUT --out DIR [--filter F] [--particles N] [--seed S] [--config C.yaml]\n"
    "                [--set key=value]... [--plugin-path DIR]... [--strict] [--quiet]\n"
    "                [--reference REF.txt] [--print-config]\n"
    "  --reference REF.txt: a reference trajectory (`t x y theta` lines) drawn in\n"
    "  map-figure.png, aligned to the estimate as `rbpf eval` aligns it\n"
    "  SIGINT or SIGTERM: the outputs of the scans mapped so far are written, exit 4 (a second\n"
    "  signal stops at once). A log cut short or corrupt part-way: the scans before the error\n"
    "  are mapped, exit 5 (--strict: exit 2, nothing written)\n";

// SIGINT or SIGTERM (StopSignals, taken between steps): the step in hand is finished and the
// outputs of what was mapped are written (exit 4); a second signal ends the process at once.
constexpr int kExitInterrupted = 4;
/// The log was cut short or corrupt part-way: what was read before it is mapped.
constexpr int kExitInputCut = 5;

run::MapConfig buildConfig(const Args& args) {
    run::MapConfig config;
    if (const auto c = args.value("config")) config.applyYamlFile(*c);
    if (const auto f = args.value("filter")) config.filter = *f;
    if (const auto n = args.integer("particles")) {
        if (*n < 1) throw ConfigError("option --particles: must be at least 1");
        config.particles = static_cast<std::size_t>(*n);
    }
    if (const auto s = args.integer("seed")) {
        if (*s < 0) throw ConfigError("option --seed: must be >= 0");
        config.seed = static_cast<std::uint64_t>(*s);
    }
    if (args.flag("strict")) config.source.limits.strict = true;
    if (const auto r = args.value("reference")) config.reference = *r;
    for (const auto& kv : args.values("set")) config.applySet(kv);
    config.source.warn = [](const std::string& message) {
        std::fprintf(stderr, "rbpf map: warning: %s\n", message.c_str());
    };
    return config;
}

}  // namespace

int runMap(const std::vector<std::string>& argv) {
    const Args args(
        argv, {"out", "filter", "particles", "seed", "config", "set", "plugin-path", "reference"},
        {"quiet", "print-config", "help", "strict"});
    if (args.flag("help")) {
        std::fputs(kMapUsage, stdout);
        return 0;
    }
    const run::MapConfig config = buildConfig(args);
    const auto registry = std::make_shared<const plugin::FilterRegistry>(
        plugin::FilterRegistry::discover(args.values("plugin-path")));
    if (!args.flag("quiet"))
        for (const auto& d : registry->diagnostics())
            std::fprintf(stderr, "rbpf map: warning: %s\n", d.message.c_str());
    const ParamSet params = config.resolveParams(registry->filterParams(config.filter));
    if (args.flag("print-config")) {
        std::fputs(config.toYaml(params).c_str(), stdout);
        return 0;
    }
    if (args.positional().size() != 1)
        throw ConfigError(std::string("expected one INPUT log\n") + kMapUsage);
    const auto out = args.value("out");
    if (!out) throw ConfigError(std::string("missing --out DIR\n") + kMapUsage);
    const std::string input = args.positional().front();
    // A reference that cannot be read is an error now, not after the run.
    if (!config.reference.empty()) (void)eval::readTrajectory(config.reference);
    const bool quiet = args.flag("quiet");

    StopSignals stop;
    const auto session = run::Session::openLog(input, config, registry);
    ProgressLine progress(!quiet);
    int signal = 0;
    while (const auto stats = session->step()) {
        progress.update(session->processed(), session->progress(), stats->n_eff, stats->particles);
        if ((signal = stop.taken()) != 0) break;
    }
    stop.release();  // from here a signal takes its default action: it ends the process at once
    progress.finish();
    if (signal)
        session->requestStop(signal == SIGINT ? "interrupted (SIGINT)" : "interrupted (SIGTERM)");
    const double wall = session->elapsedSeconds();
    session->finish(*out);
    if (signal) {
        std::fprintf(stderr, "rbpf map: %s after %zu scans; their outputs are in %s\n",
                     session->stopReason().c_str(), session->processed(), out->c_str());
        std::printf("%s\n", (std::filesystem::path(*out) / "map.png").string().c_str());
        return kExitInterrupted;
    }
    if (!session->inputError().empty()) {
        std::fprintf(stderr,
                     "rbpf map: %s\nrbpf map: the %zu scans read before it are mapped; their "
                     "outputs are in %s (--strict makes this an error)\n",
                     session->inputError().c_str(), session->processed(), out->c_str());
        std::printf("%s\n", (std::filesystem::path(*out) / "map.png").string().c_str());
        return kExitInputCut;
    }

    if (!quiet) {
        const std::size_t steps = session->processed();
        std::fprintf(stderr,
                     "rbpf map: %zu scans in %.1f s (%.1f ms/scan) with %s, %zu particles\n", steps,
                     wall, 1000.0 * wall / static_cast<double>(steps), config.filter.c_str(),
                     config.particles);
    }
    std::printf("%s\n", (std::filesystem::path(*out) / "map.png").string().c_str());
    return 0;
}

}  // namespace rbpf::cli
