#include "Commands.h"

#include <rbpf/core/Errors.h>

#include <cstdio>
#include <cstring>
#include <exception>
#include <string>
#include <vector>

namespace {

constexpr const char* kUsage =
    "usage: rbpf <command> [options]\n"
    "\n"
    "commands:\n"
    "  map INPUT --out DIR [--filter F] [--particles N] [--seed S] [--config C.yaml]\n"
    "                      [--set key=value]... [--plugin-path DIR]... [--quiet] [--print-config]\n"
    "                                    batch mapping; writes map.png, map.pgm/.yaml, "
    "trajectories,\n"
    "                                    report.json into DIR\n"
    "  eval --estimate T.txt --reference R.txt [--relations REL]... [--tolerance S] [--json]\n"
    "                                    ATE after SE(2) alignment; Kummerle relative error\n"
    "  convert IN OUT [--format obs|sf]  CARMEN -> rawlog; observations-only <-> sensory-frames\n"
    "  info INPUT                        counts, duration, sensors, rates, beam layout\n"
    "  filters [--plugin-path DIR]...    list filters and their parameters\n"
    "  sim [CONFIG.yaml] --out DIR [--world lab|building|IMAGE] [--seed S] ...\n"
    "                                    simulated world and robot with exact ground truth\n"
    "  live [CONFIG.yaml] --out DIR [--simulated] [--duration S] [--filter F] [--particles N]\n"
    "                                    live mapping (Kobuki + lidar, or the simulated robot);\n"
    "                                    rbpf map's outputs plus live.rawlog; Ctrl-C saves\n"
    "  bench SPEC.yaml --out DIR [-j N] [--quiet] [--datasets DIR] [--commit SHA]\n"
    "                                    every dataset x filter x N x seed as rbpf map runs;\n"
    "                                    results.csv, report.md (95 % intervals), plots\n"
    "\n"
    "exit codes: 0 success, 1 bad usage or config, 2 unreadable or invalid input, 3 runtime "
    "failure\n";

}  // namespace

int main(int argc, char** argv) {
    if (argc < 2 || !std::strcmp(argv[1], "--help") || !std::strcmp(argv[1], "-h") ||
        !std::strcmp(argv[1], "help")) {
        std::fputs(kUsage, argc < 2 ? stderr : stdout);
        return argc < 2 ? 1 : 0;
    }
    const std::string command = argv[1];
    const std::vector<std::string> args(argv + 2, argv + argc);
    try {
        if (command == "map") return rbpf::cli::runMap(args);
        if (command == "eval") return rbpf::cli::runEval(args);
        if (command == "convert") return rbpf::cli::runConvert(args);
        if (command == "info") return rbpf::cli::runInfo(args);
        if (command == "filters") return rbpf::cli::runFilters(args);
        if (command == "sim") return rbpf::cli::runSim(args);
        if (command == "live") return rbpf::cli::runLive(args);
        if (command == "bench") return rbpf::cli::runBench(args);
        std::fprintf(stderr, "rbpf: unknown command '%s'\n\n%s", command.c_str(), kUsage);
        return 1;
    } catch (const rbpf::ConfigError& e) {
        std::fprintf(stderr, "rbpf %s: %s\n", command.c_str(), e.what());
        return 1;
    } catch (const rbpf::IoError& e) {
        std::fprintf(stderr, "rbpf %s: %s\n", command.c_str(), e.what());
        return 2;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "rbpf %s: error: %s\n", command.c_str(), e.what());
        return 3;
    }
}
