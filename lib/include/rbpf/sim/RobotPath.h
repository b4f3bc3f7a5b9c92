#pragma once

#include <rbpf/core/Pose2.h>
#include <rbpf/sim/World.h>

#include <string>
#include <vector>

namespace rbpf::sim {

/// How the robot drives: straight segments between waypoints at `speed`, turning on the spot
/// at `turn_rate` at each waypoint (a differential drive's simplest tour), scanned at `rate`.
struct PathParams {
    double speed = 0.5;            ///< m/s
    double turn_rate = 0.8;        ///< rad/s
    double rate = 10.0;            ///< scans per second
    double clearance = 0.35;       ///< m kept from walls by the automatic exploration
    double explore_spacing = 1.5;  ///< m between nodes of the exploration graph
    int laps = 1;                  ///< the waypoint sequence is driven this many times
    double start_time = 1.0e9;     ///< timestamp of the first scan, s
};

/// A 2D point to drive through (m, world frame).
struct Waypoint {
    double x = 0.0;
    double y = 0.0;
};

/// Reads `x y` per line ('#' comments, blank lines skipped). IoError naming file and line.
std::vector<Waypoint> readWaypoints(const std::string& path);

/// Parses "x,y;x,y;..." (the CLI/YAML list form). ConfigError naming `option`.
std::vector<Waypoint> parseWaypointList(const std::string& text, const std::string& option);

/// A tour of the free space reachable at `clearance`: nodes at the most open cell of each
/// explore_spacing block, visited greedily nearest-first along clear straight edges, ending back
/// at the start (so the tour closes loops), then shortened where a straight line stays clear.
/// Deterministic. Throws ConfigError when no free space is wide enough for the clearance.
std::vector<Waypoint> exploreWaypoints(const World& world, const PathParams& params);

/// Throws ConfigError naming `option` and the waypoint number (1-based) when a waypoint lies in
/// a wall or a segment between two waypoints crosses one, or when there are fewer than 2. With
/// `robot_radius` > 0, a robot of that radius driving the tour must not touch a wall either.
void checkWaypoints(const World& world, const std::vector<Waypoint>& waypoints,
                    const std::string& option, double robot_radius = 0.0);

/// One sampled instant: the true pose, and the motion since the previous sample as robot-frame
/// increments, one per motion primitive (rotation or translation) it spans.
struct PathSample {
    TimedPose pose;
    std::vector<Pose2> pieces;
};

/// Samples the drive through `waypoints` (laps times; a lap that does not end where it began
/// drives back to the first waypoint) every 1/rate seconds from start_time; sample 0 is at the
/// first waypoint facing the second. Throws ConfigError naming the option for bad parameters.
std::vector<PathSample> samplePath(const std::vector<Waypoint>& waypoints,
                                   const PathParams& params);

/// Throws ConfigError naming the option when a parameter is out of range.
void validate(const PathParams& params);

}  // namespace rbpf::sim
