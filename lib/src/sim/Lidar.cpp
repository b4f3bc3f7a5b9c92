#include <rbpf/sim/Lidar.h>

#include <rbpf/core/Errors.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace rbpf::sim {

double castRay(const World& world, double x, double y, double angle, double max_range) {
    // Grid traversal (Amanatides & Woo 1987): step from cell boundary to cell boundary, so the
    // returned distance is the exact entry point of the first occupied cell.
    const double dx = std::cos(angle), dy = std::sin(angle);
    const double r = world.resolution;
    const double gx = (x - world.origin_x) / r, gy = (y - world.origin_y) / r;  // in cells
    int cx = static_cast<int>(std::floor(gx)), cy = static_cast<int>(std::floor(gy));
    if (world.isOccupied(cx, cy)) return 0.0;
    constexpr double kInf = std::numeric_limits<double>::infinity();
    const int step_x = dx > 0 ? 1 : -1, step_y = dy > 0 ? 1 : -1;
    // Distance along the ray (m) to the next vertical / horizontal cell boundary, and per cell.
    const double t_dx = dx != 0.0 ? r / std::abs(dx) : kInf;
    const double t_dy = dy != 0.0 ? r / std::abs(dy) : kInf;
    double t_x = dx != 0.0 ? ((dx > 0 ? cx + 1 : cx) - gx) * r / dx : kInf;
    double t_y = dy != 0.0 ? ((dy > 0 ? cy + 1 : cy) - gy) * r / dy : kInf;
    while (true) {
        const bool along_x = t_x < t_y;
        const double t = along_x ? t_x : t_y;
        if (t >= max_range) return max_range;
        if (along_x) {
            cx += step_x;
            t_x += t_dx;
        } else {
            cy += step_y;
            t_y += t_dy;
        }
        if (world.isOccupied(cx, cy)) {
            // From the boundary's own coordinate rather than the running sum, so a wall at a
            // known distance comes back without accumulated rounding.
            const double exact = along_x
                                     ? (world.origin_x + (step_x > 0 ? cx : cx + 1) * r - x) / dx
                                     : (world.origin_y + (step_y > 0 ? cy : cy + 1) * r - y) / dy;
            return std::clamp(exact, 0.0, max_range);
        }
    }
}

io::Scan simulateScan(const World& world, const LidarParams& p, const Pose2& robot,
                      double timestamp, filter::Random& rng) {
    io::Scan scan;
    scan.timestamp = timestamp;
    scan.sensor_pose = p.mount;
    const int n = p.beams;
    scan.angle_min = static_cast<float>(-0.5 * p.fov);
    scan.angle_increment = static_cast<float>(n > 1 ? p.fov / (n - 1) : 1.0);
    scan.max_range = static_cast<float>(p.max_range);
    scan.max_usable_range = scan.max_range;
    scan.ranges.resize(static_cast<std::size_t>(n));
    scan.valid.resize(static_cast<std::size_t>(n));
    const Pose2 sensor = robot.oplus(p.mount);
    for (int k = 0; k < n; ++k) {
        const double a = -0.5 * p.fov + (n > 1 ? k * p.fov / (n - 1) : 0.0);
        const double truth = castRay(world, sensor.x, sensor.y, sensor.theta + a, p.max_range);
        double range = truth;
        bool hit = truth < p.max_range;
        // Draw every random number for every beam, in a fixed order, so changing one
        // probability does not reshuffle the others' streams.
        const double u_drop = rng.uniform(), u_spur = rng.uniform(), u_short = rng.uniform();
        const double noise = rng.normal();
        if (hit && p.dropout > 0 && u_drop < p.dropout) hit = false;
        if (p.spurious > 0 && u_spur < p.spurious) {
            range = p.min_range + u_short * (std::min(truth, p.max_range) - p.min_range);
            hit = true;
        } else if (hit) {
            range = truth + p.range_noise * noise;
        }
        if (hit && (range >= p.max_range || range < p.min_range)) hit = false;
        const std::size_t i = static_cast<std::size_t>(k);
        scan.ranges[i] = hit ? static_cast<float>(range) : static_cast<float>(p.max_range);
        scan.valid[i] = hit ? 1 : 0;
    }
    return scan;
}

void validate(const LidarParams& p) {
    if (p.beams < 2 || p.beams > 100000)
        throw ConfigError("option --beams: must be in [2, 100000]");
    if (!(p.fov > 0.0 && p.fov <= 2 * M_PI + 1e-9))
        throw ConfigError("option --fov: must be in (0, 360] degrees");
    if (!(p.max_range > 0.0 && p.max_range <= 1000.0))
        throw ConfigError("option --max-range: must be in (0, 1000] m");
    if (!(p.min_range >= 0.0 && p.min_range < p.max_range))
        throw ConfigError("option --min-range: must be in [0, max-range) m");
    if (!(p.range_noise >= 0.0 && p.range_noise <= 10.0))
        throw ConfigError("option --range-noise: must be in [0, 10] m");
    if (!(p.dropout >= 0.0 && p.dropout <= 1.0))
        throw ConfigError("option --dropout: must be a probability in [0, 1]");
    if (!(p.spurious >= 0.0 && p.spurious <= 1.0))
        throw ConfigError("option --spurious: must be a probability in [0, 1]");
}

}  // namespace rbpf::sim
