#include "Args.h"
#include "Commands.h"
#include "ProgressLine.h"
#include "StopSignals.h"

#include <rbpf/core/Errors.h>
#include <rbpf/eval/TrajectoryIO.h>
#include <rbpf/plugin/FilterRegistry.h>
#include <rbpf/run/MapConfig.h>
#include <rbpf/run/Session.h>
#include <rbpf/run/SessionFile.h>

#include <algorithm>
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
    "                [--checkpoint FILE [--checkpoint-every N]]\n"
    "       rbpf map --resume FILE --out DIR [INPUT] [--checkpoint FILE [--checkpoint-every N]]\n"
    "  --reference REF.txt: a reference trajectory (`t x y theta` lines) drawn in\n"
    "  map-figure.png, aligned to the estimate as `rbpf eval` aligns it\n"
    "  SIGINT or SIGTERM: the outputs of the scans mapped so far are written, exit 4 (a second\n"
    "  signal stops at once). A log cut short or corrupt part-way: the scans before the error\n"
    "  are mapped, exit 5 (--strict: exit 2, nothing written)\n"
    "  --checkpoint FILE: saves the run to the session FILE every N scans (default 500) and\n"
    "  when it is interrupted; --resume FILE goes on from the scan it holds with its filter,\n"
    "  particles, seed and parameters, exactly as the uninterrupted run (INPUT: the log, when\n"
    "  it was moved)\n";

/// Scans between two saves of --checkpoint when --checkpoint-every is not given.
constexpr long long kDefaultCheckpointEvery = 500;

// SIGINT or SIGTERM (StopSignals, taken between steps): the step in hand is finished and the
// outputs of what was mapped are written (exit 4); a second signal ends the process at once.
constexpr int kExitInterrupted = 4;
/// The log was cut short or corrupt part-way: what was read before it is mapped.
constexpr int kExitInputCut = 5;
/// Unusable input: here a log none of whose scans has a usable range.
constexpr int kExitBadInput = 2;

void printWarning(const std::string& message) {
    std::fprintf(stderr, "rbpf map: warning: %s\n", message.c_str());
}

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
    config.source.warn = printWarning;
    return config;
}

/// With --resume the run keeps the configuration it was saved with: options that would set
/// another are refused, naming what the file holds.
void checkResumeOptions(const Args& args, const run::SessionFile& saved, const std::string& file) {
    for (const char* option : {"config", "set"})
        if (!args.values(option).empty())
            throw ConfigError(std::string("option --") + option +
                              ": a resumed run keeps the configuration it was saved with (" + file +
                              ")");
    if (args.flag("strict"))
        throw ConfigError(
            "option --strict: a resumed run keeps the configuration it was saved "
            "with (" +
            file + ")");
    const std::string holds = file + " holds a run of " + saved.filter + ", " +
                              std::to_string(saved.particles) + " particles, seed " +
                              std::to_string(saved.seed);
    if (const auto f = args.value("filter"); f && *f != saved.filter)
        throw ConfigError("option --filter " + *f + ": " + holds);
    if (const auto n = args.integer("particles");
        n && *n != static_cast<long long>(saved.particles))
        throw ConfigError("option --particles " + std::to_string(*n) + ": " + holds);
    if (const auto seed = args.integer("seed"); seed && *seed != static_cast<long long>(saved.seed))
        throw ConfigError("option --seed " + std::to_string(*seed) + ": " + holds);
    if (args.value("reference"))
        throw ConfigError(
            "option --reference: a resumed run keeps the reference it was saved "
            "with (" +
            file + ")");
}

}  // namespace

int runMap(const std::vector<std::string>& argv) {
    const Args args(argv,
                    {"out", "filter", "particles", "seed", "config", "set", "plugin-path",
                     "reference", "checkpoint", "checkpoint-every", "resume"},
                    {"quiet", "print-config", "help", "strict"});
    if (args.flag("help")) {
        std::fputs(kMapUsage, stdout);
        return 0;
    }
    // Before any thread starts (the engine's pool): blocked in all of them, a signal waits to
    // be taken between steps.
    StopSignals stop;
    const auto resume = args.value("resume");
    const bool quiet = args.flag("quiet");
    // Only the filter's own plugin is loaded: a run maps no other plugin's libraries.
    const auto registryFor = [&](const std::string& filter) {
        auto r = std::make_shared<const plugin::FilterRegistry>(
            plugin::FilterRegistry::discoverFor(filter, args.values("plugin-path")));
        if (!quiet)
            for (const auto& d : r->diagnostics()) printWarning(d.message);
        return r;
    };
    const auto checkpoint = args.value("checkpoint");
    const long long checkpoint_every =
        args.integer("checkpoint-every").value_or(kDefaultCheckpointEvery);
    if (checkpoint_every < 1) throw ConfigError("option --checkpoint-every: must be at least 1");
    if (args.integer("checkpoint-every") && !checkpoint)
        throw ConfigError("option --checkpoint-every: needs --checkpoint FILE");

    std::unique_ptr<run::Session> session;
    if (resume) {
        if (args.flag("print-config"))
            throw ConfigError("option --print-config: not with --resume (the session holds it)");
        if (args.positional().size() > 1)
            throw ConfigError(std::string("expected at most one INPUT log with --resume\n") +
                              kMapUsage);
        const run::SessionFile saved = run::readSessionFile(*resume);
        checkResumeOptions(args, saved, *resume);
        if (!args.value("out")) throw ConfigError(std::string("missing --out DIR\n") + kMapUsage);
        run::ResumeOptions how;
        if (!args.positional().empty()) how.log = args.positional().front();
        how.warn = printWarning;
        session = run::Session::resume(saved, *resume, registryFor(saved.filter), {}, how);
        if (!quiet)
            std::fprintf(stderr, "rbpf map: resuming %s at scan %zu of %s (%s, %zu particles)\n",
                         resume->c_str(), session->processed(), session->input().c_str(),
                         saved.filter.c_str(), saved.particles);
    } else {
        const run::MapConfig config = buildConfig(args);
        const auto registry = registryFor(config.filter);
        const ParamSet params = config.resolveParams(registry->filterParams(config.filter));
        if (args.flag("print-config")) {
            std::fputs(config.toYaml(params).c_str(), stdout);
            return 0;
        }
        if (args.positional().size() != 1)
            throw ConfigError(std::string("expected one INPUT log\n") + kMapUsage);
        if (!args.value("out")) throw ConfigError(std::string("missing --out DIR\n") + kMapUsage);
        // A reference that cannot be read is an error now, not after the run.
        if (!config.reference.empty()) (void)eval::readTrajectory(config.reference);
        session = run::Session::openLog(args.positional().front(), config, registry);
    }
    if (checkpoint && !session->canSave())
        throw ConfigError("option --checkpoint: " + session->whyNotSavable());
    const std::string out = *args.value("out");
    const run::MapConfig& config = session->config();

    ProgressLine progress(!quiet);
    int signal = 0;
    while (const auto stats = session->step()) {
        progress.update(session->processed(), session->progress(), stats->n_eff, stats->particles);
        if ((signal = stop.taken()) != 0) break;
        if (checkpoint && session->processed() % static_cast<std::size_t>(checkpoint_every) == 0)
            session->save(*checkpoint);
    }
    // Interrupted: the session file holds the last step, so --resume goes on from there.
    if (signal && checkpoint) session->save(*checkpoint);
    stop.release();  // from here a signal takes its default action: it ends the process at once
    progress.finish();
    if (signal)
        session->requestStop(signal == SIGINT ? "interrupted (SIGINT)" : "interrupted (SIGTERM)");
    const double wall = session->elapsedSeconds();
    const auto& step_stats = session->record().steps;
    const bool nothing_usable =
        !step_stats.empty() && std::all_of(step_stats.begin(), step_stats.end(), [](const auto& s) {
            return (s.flags & filter::StepStats::kEmptyScan) != 0;
        });
    session->finishAndRelease(out);
    if (signal) {
        std::fprintf(stderr, "rbpf map: %s after %zu scans; their outputs are in %s\n",
                     session->stopReason().c_str(), session->processed(), out.c_str());
        std::printf("%s\n", (std::filesystem::path(out) / "map.png").string().c_str());
        return kExitInterrupted;
    }
    if (!session->inputError().empty()) {
        std::fprintf(stderr,
                     "rbpf map: %s\nrbpf map: the %zu scans read before it are mapped; their "
                     "outputs are in %s (--strict makes this an error)\n",
                     session->inputError().c_str(), session->processed(), out.c_str());
        std::printf("%s\n", (std::filesystem::path(out) / "map.png").string().c_str());
        return kExitInputCut;
    }
    if (nothing_usable) {
        std::fprintf(stderr,
                     "rbpf map: %s: none of its %zu scans has a usable range (every beam NaN, "
                     "infinite, under source.min_range or without a return): nothing was "
                     "mapped; the outputs are in %s\n",
                     session->input().c_str(), session->processed(), out.c_str());
        return kExitBadInput;
    }

    if (!quiet) {
        const std::size_t steps = session->processed() - session->resumedAt();
        std::fprintf(stderr,
                     "rbpf map: %zu scans in %.1f s (%.1f ms/scan) with %s, %zu particles%s\n",
                     steps, wall, steps ? 1000.0 * wall / static_cast<double>(steps) : 0.0,
                     config.filter.c_str(), config.particles,
                     session->resumedAt() ? " (after the saved ones)" : "");
    }
    std::printf("%s\n", (std::filesystem::path(out) / "map.png").string().c_str());
    return 0;
}

}  // namespace rbpf::cli
