#pragma once

#include <rbpf/sim/World.h>

#include <cstdint>
#include <string>
#include <vector>

namespace rbpf::sim {

/// Shape of a procedurally generated indoor world (metres). Rooms come from a recursive split
/// of the floor; every split wall gets a door (so all rooms connect), long splits become
/// corridors with a door every `corridor_door_spacing`, and extra doors make loops.
struct WorldGenParams {
    double size_x = 20.0;
    double size_y = 15.0;
    double resolution = 0.05;
    double wall_thickness = 0.15;
    double door_width = 0.9;
    double min_room = 3.0;  ///< rooms are split until no side exceeds max_room ...
    double max_room = 6.0;  ///< ... and no side is split below min_room
    double corridor_width = 1.8;
    double corridor_min_span = 14.0;       ///< a split this long or longer becomes a corridor
    double corridor_door_spacing = 5.0;    ///< doors along each corridor wall, m apart
    double extra_door_probability = 0.35;  ///< chance of a second door on a split wall (loops)
    int clutter = 0;                       ///< boxes of furniture to try to place
    double clutter_min = 0.3;              ///< box side range, m
    double clutter_max = 1.0;
    double robot_clearance = 0.35;  ///< clutter never cuts the free space this far from walls
    /// Islands: free-standing blocks centred in large rooms, so the robot can circle them.
    int islands = 0;
    double island_size_x = 1.6;
    double island_size_y = 0.8;
};

/// Presets by name: "lab" (6 x 3.2 m, one room, a central bench, a little clutter: the size of
/// the paper's real experiment), "corridor" (12 x 2 m, closed ends, nothing else), "office"
/// (24 x 16 m), "building" (60 x 40 m, corridors, many rooms, clutter). Throws ConfigError
/// naming the option `option` for an unknown name.
WorldGenParams worldPreset(const std::string& name, const std::string& option = "--world");
/// Names accepted by worldPreset().
std::vector<std::string> worldPresetNames();

/// Generates a world deterministically from (params, seed). The whole free space is one
/// connected component at `robot_clearance`. Throws ConfigError for inconsistent sizes.
World generateWorld(const WorldGenParams& params, std::uint64_t seed);

}  // namespace rbpf::sim
