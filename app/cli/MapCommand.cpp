#include "Args.h"
#include "Commands.h"
#include "ProgressLine.h"

#include <rbpf/core/Errors.h>
#include <rbpf/io/Source.h>
#include <rbpf/plugin/FilterRegistry.h>
#include <rbpf/run/MapConfig.h>
#include <rbpf/run/MapOutputs.h>
#include <rbpf/run/Report.h>
#include <rbpf/run/ResourceUsage.h>
#include <rbpf/run/Runner.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>

namespace rbpf::cli {

namespace {

constexpr const char* kMapUsage =
    "usage: rbpf map INPUT --out DIR [--filter F] [--particles N] [--seed S] [--config C.yaml]\n"
    "                [--set key=value]... [--plugin-path DIR]... [--strict] [--quiet]\n"
    "                [--print-config]\n";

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
    for (const auto& kv : args.values("set")) config.applySet(kv);
    config.source.warn = [](const std::string& message) {
        std::fprintf(stderr, "rbpf map: warning: %s\n", message.c_str());
    };
    return config;
}

}  // namespace

int runMap(const std::vector<std::string>& argv) {
    const Args args(argv, {"out", "filter", "particles", "seed", "config", "set", "plugin-path"},
                    {"quiet", "print-config", "help", "strict"});
    if (args.flag("help")) {
        std::fputs(kMapUsage, stdout);
        return 0;
    }
    const run::MapConfig config = buildConfig(args);
    const auto registry = plugin::FilterRegistry::discover(args.values("plugin-path"));
    if (!args.flag("quiet"))
        for (const auto& d : registry.diagnostics())
            std::fprintf(stderr, "rbpf map: warning: %s\n", d.message.c_str());
    const ParamSet params = config.resolveParams(registry.filterParams(config.filter));
    if (args.flag("print-config")) {
        std::fputs(config.toYaml(params).c_str(), stdout);
        return 0;
    }
    if (args.positional().size() != 1)
        throw ConfigError(std::string("expected one INPUT log\n") + kMapUsage);
    const auto out = args.value("out");
    if (!out) throw ConfigError(std::string("missing --out DIR\n") + kMapUsage);
    const std::string input = args.positional().front();
    const bool quiet = args.flag("quiet");

    filter::EngineConfig engine_config;
    engine_config.particles = config.particles;
    engine_config.seed = config.seed;
    engine_config.params = params;
    run::Runner runner(io::openSource(input, config.source),
                       registry.create(config.filter, engine_config));

    const auto start = std::chrono::steady_clock::now();
    ProgressLine progress(!quiet);
    std::size_t steps = 0;
    while (const auto stats = runner.step()) {
        ++steps;
        progress.update(steps, runner.source().progress(), stats->n_eff, stats->particles);
    }
    progress.finish();
    if (steps == 0) throw IoError(input + ": no laser scans to map");

    const auto final_state = runner.engine().snapshot();
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    run::writeMapOutputs(*out, *final_state, runner.record(), config);

    run::ReportInputs report;
    report.input = input;
    report.config = &config;
    report.params = &params;
    report.record = &runner.record();
    report.memory = runner.engine().memory();
    report.usage = run::currentResourceUsage();
    report.wall_seconds = wall;
    run::writeTextFile((std::filesystem::path(*out) / "report.json").string(),
                       run::buildReportJson(report));

    if (!quiet)
        std::fprintf(stderr,
                     "rbpf map: %zu scans in %.1f s (%.1f ms/scan) with %s, %zu particles\n", steps,
                     wall, 1000.0 * wall / static_cast<double>(steps), config.filter.c_str(),
                     config.particles);
    std::printf("%s\n", (std::filesystem::path(*out) / "map.png").string().c_str());
    return 0;
}

}  // namespace rbpf::cli
