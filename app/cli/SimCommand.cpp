#include "Args.h"
#include "Commands.h"

#include <rbpf/core/Errors.h>
#include <rbpf/sim/SimConfig.h>
#include <rbpf/sim/Simulator.h>

#include <cstdio>
#include <string>

namespace rbpf::cli {

namespace {

constexpr const char* kSimUsage =
    "usage: rbpf sim [CONFIG.yaml] --out DIR [options]\n"
    "  world:    --world lab|corridor|office|building|IMAGE|MAP.yaml|FILE.gridmap (default lab)\n"
    "            --resolution M (0.05; m per cell or pixel)  --world-size WxH (procedural, m)\n"
    "            --seed S (1)\n"
    "  path:     --waypoints FILE|'x,y;x,y;...' (default: explore the free space, closing loops)\n"
    "            --laps N (1)  --speed M/S (0.5)  --turn-rate DEG/S (45.8)  --rate HZ (10)\n"
    "            --clearance M (0.35)  --explore-spacing M (1.5)  --start-time S (1e9)\n"
    "  lidar:    --beams N (181)  --fov DEG (180)  --max-range M (30)  --min-range M (0.02)\n"
    "            --range-noise M (0.01)  --dropout P (0)  --spurious P (0)\n"
    "  odometry: --srr --srt --str --stt (0.02 0.01 0.005 0.02)  --wheelbase M (0.23)\n"
    "            --wheel-radius-error E  --wheel-radius-error-left E  --wheel-radius-error-right "
    "E\n"
    "            --wheelbase-error E (relative, 0)  --gyro  --gyro-noise RAD (0.002)\n"
    "            --odom-start world|origin (world)\n"
    "  output:   --format obs|sf (rawlog layout, obs)  --exact (no noise, no systematic error)\n"
    "writes DIR/sim.rawlog, sim.clf, groundtruth.txt, odometry.txt, map.png, map.pgm, map.yaml,\n"
    "sim.relations, sim.loops, waypoints.txt, sim.yaml; the same seed gives the same bytes\n";

}  // namespace

int runSim(const std::vector<std::string>& argv) {
    std::vector<std::string> values = sim::SimConfig::valueKeys();
    values.push_back("out");
    std::vector<std::string> flags = sim::SimConfig::flagKeys();
    flags.push_back("help");
    const Args args(argv, values, flags);
    if (args.flag("help")) {
        std::fputs(kSimUsage, stdout);
        return 0;
    }
    if (args.positional().size() > 1)
        throw ConfigError(std::string("expected at most one CONFIG.yaml\n") + kSimUsage);
    const auto out = args.value("out");
    if (!out) throw ConfigError(std::string("missing --out DIR\n") + kSimUsage);

    sim::SimConfig config;
    if (!args.positional().empty()) config.applyYamlFile(args.positional().front());
    // --exact first, so noise options given with it still apply.
    if (args.flag("exact")) config.makeExact();
    if (args.flag("gyro")) config.odometry.gyro = true;
    for (const auto& key : sim::SimConfig::valueKeys())
        for (const auto& v : args.values(key)) config.set(key, v, "option --" + key);

    const sim::SimSummary s = sim::runSimulation(config, *out);
    std::fprintf(stderr,
                 "rbpf sim: %zu scans, %.1f s, %.1f m driven in a %d x %d cell world; "
                 "%zu relations, %zu loop relations\n",
                 s.scans, s.duration, s.path_length, s.world_width, s.world_height, s.relations,
                 s.loops);
    std::printf("%s\n", out->c_str());
    return 0;
}

}  // namespace rbpf::cli
