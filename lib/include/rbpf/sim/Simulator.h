#pragma once

#include <rbpf/sim/SimConfig.h>
#include <rbpf/sim/World.h>

#include <cstddef>
#include <string>

namespace rbpf::sim {

/// The world a config names: a preset generated from the seed, a map_server YAML, a .gridmap
/// (optionally .gz) or an image. ConfigError naming --world for an unknown name, IoError for an
/// unreadable file.
World resolveWorld(const SimConfig& config);

/// What a run produced.
struct SimSummary {
    std::size_t scans = 0;
    double duration = 0.0;     ///< s
    double path_length = 0.0;  ///< m
    std::size_t relations = 0;
    std::size_t loops = 0;
    int world_width = 0, world_height = 0;  ///< cells
};

/// Runs the simulation and writes `out_dir` (created if missing): sim.rawlog, sim.clf,
/// groundtruth.txt, odometry.txt, map.png, map.pgm + map.yaml (the world), sim.relations,
/// sim.loops, waypoints.txt and sim.yaml (the effective config). The same config gives the same
/// bytes. Throws ConfigError / IoError naming the option or file.
SimSummary runSimulation(const SimConfig& config, const std::string& out_dir);

}  // namespace rbpf::sim
