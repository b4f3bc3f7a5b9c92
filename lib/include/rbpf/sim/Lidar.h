#pragma once

#include <rbpf/core/Pose2.h>
#include <rbpf/filter/Random.h>
#include <rbpf/io/Scan.h>
#include <rbpf/sim/World.h>

namespace rbpf::sim {

/// A 2D lidar: `beams` rays spread evenly over `fov` (first at -fov/2, last at +fov/2, counter-
/// clockwise, MRPT's convention; a 180-degree fan of 181 beams is exactly CARMEN's), mounted
/// at `mount` on the robot.
struct LidarParams {
    int beams = 181;
    double fov = M_PI;          ///< radians, (0, 2 pi]
    double max_range = 30.0;    ///< m; nothing within it gives max_range, flagged invalid
    double min_range = 0.02;    ///< m
    double range_noise = 0.01;  ///< m, sigma of additive Gaussian noise on each return
    double dropout = 0.0;       ///< probability that a beam returns nothing
    double spurious = 0.0;      ///< probability of a short return, uniform in [min, true)
    Pose2 mount;                ///< sensor pose on the robot
};

/// Exact ray casting: distance (m) from (x, y) along `angle` (world frame) to the first wall
/// cell's boundary, visiting every cell the ray crosses (grid traversal, no sampling step);
/// `max_range` when no wall is closer. The raster border counts as a wall.
double castRay(const World& world, double x, double y, double angle, double max_range);

/// One simulated scan at robot pose `robot` (world frame) and time `timestamp` (s).
/// `rng` drives noise, dropouts and spurious returns (unused when they are all zero).
io::Scan simulateScan(const World& world, const LidarParams& params, const Pose2& robot,
                      double timestamp, filter::Random& rng);

/// Throws ConfigError naming the option when a parameter is out of range.
void validate(const LidarParams& params);

}  // namespace rbpf::sim
