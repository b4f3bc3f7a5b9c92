#include <rbpf/sim/Simulator.h>

#include <rbpf/core/Errors.h>
#include <rbpf/export/MapImage.h>
#include <rbpf/export/TrajectoryWriter.h>
#include <rbpf/filter/Random.h>
#include <rbpf/mrpt/Grids.h>
#include <rbpf/mrpt/RawlogWriter.h>
#include <rbpf/sim/CarmenLogWriter.h>
#include <rbpf/sim/GroundTruthRelations.h>
#include <rbpf/sim/WorldGenerator.h>

#include <mrpt/maps/COccupancyGridMap2D.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

namespace rbpf::sim {

namespace {

bool endsWith(const std::string& s, const std::string& tail) {
    return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

void writeText(const std::string& path, const std::string& text) {
    std::ofstream out(path, std::ios::binary);
    out << text;
    out.close();
    if (!out) throw IoError::at(path, 0, "cannot write file");
}

}  // namespace

World resolveWorld(const SimConfig& c) {
    const std::string& w = c.world;
    if (!std::filesystem::exists(w)) {
        WorldGenParams p = worldPreset(w, "--world");
        p.resolution = c.resolution;
        if (c.size_x > 0) {
            p.size_x = c.size_x;
            p.size_y = c.size_y;
        }
        return generateWorld(p, c.seed);
    }
    if (endsWith(w, ".yaml") || endsWith(w, ".yml")) return loadWorldMapYaml(w);
    if (endsWith(w, ".gridmap") || endsWith(w, ".gridmap.gz")) return loadWorldGridmap(w);
    return loadWorldImage(w, c.resolution);
}

SimSummary runSimulation(const SimConfig& c, const std::string& out_dir) {
    c.validate();
    const World world = resolveWorld(c);
    std::vector<Waypoint> waypoints;
    if (c.waypoints.empty()) {
        waypoints = exploreWaypoints(world, c.path);
    } else {
        // A file when it is one or cannot be a list (an unreadable file is an IoError).
        waypoints = std::filesystem::is_regular_file(c.waypoints) ||
                            c.waypoints.find(',') == std::string::npos
                        ? readWaypoints(c.waypoints)
                        : parseWaypointList(c.waypoints, "option --waypoints");
        checkWaypoints(world, waypoints, "option --waypoints");
    }
    const std::vector<PathSample> samples = samplePath(waypoints, c.path);

    std::error_code ec;
    std::filesystem::create_directories(out_dir, ec);
    if (!std::filesystem::is_directory(out_dir))
        throw IoError::at(out_dir, 0, "cannot create output folder");
    const auto file = [&](const char* name) {
        return (std::filesystem::path(out_dir) / name).string();
    };

    // Separate streams: the lidar's noise never shifts the odometry's, and vice versa.
    filter::Random lidar_rng = filter::Random::stream(c.seed, 1, 0);
    filter::Random odo_rng = filter::Random::stream(c.seed, 2, 0);
    const Pose2 start = samples.front().pose.pose;
    OdometrySimulator odometry(c.odometry, c.odometry_at_origin ? Pose2{} : start, start.theta);

    std::vector<std::string> comments{"simulated by rbpf sim (seed " + std::to_string(c.seed) +
                                      ", world " + c.world + ")"};
    if (c.odometry.gyro) comments.push_back("odometry heading: simulated gyro (absolute, noisy)");
    io::RawlogWriter rawlog(file("sim.rawlog"), c.layout);
    CarmenLogWriter carmen(file("sim.clf"), comments);
    std::vector<TimedPose> truth, odo_path;
    SimSummary summary;
    for (std::size_t k = 0; k < samples.size(); ++k) {
        const PathSample& s = samples[k];
        for (const Pose2& piece : s.pieces) {
            odometry.addMotion(piece);
            summary.path_length += std::hypot(piece.x, piece.y);
        }
        io::Step step;
        step.index = k;
        step.timestamp = s.pose.t;
        step.odometry = k == 0 ? odometry.pose() : odometry.endStep(s.pose.pose.theta, odo_rng);
        step.has_odometry = true;
        step.scan = simulateScan(world, c.lidar, s.pose.pose, s.pose.t, lidar_rng);
        rawlog.write(step);
        carmen.write(step);
        truth.push_back(s.pose);
        odo_path.push_back({s.pose.t, step.odometry});
    }
    rawlog.close();
    carmen.close();
    exporter::writeTrajectory(file("groundtruth.txt"), truth);
    exporter::writeTrajectory(file("odometry.txt"), odo_path);
    const auto rel = localRelations(truth);
    const auto loops = loopRelations(truth);
    writeRelations(file("sim.relations"), rel);
    writeRelations(file("sim.loops"), loops);
    const map::GridCells grid = map::toGridCells(*toOccupancyGrid(world));
    exporter::writeMapPng(grid, file("map.png"));
    exporter::writeMapPgmYaml(grid, file("map.pgm"), file("map.yaml"));
    std::string wp_text = "# x y (m): the waypoints driven through, in order\n";
    char line[96];
    for (const auto& w : waypoints) {
        std::snprintf(line, sizeof line, "%.6f %.6f\n", w.x, w.y);
        wp_text += line;
    }
    writeText(file("waypoints.txt"), wp_text);
    writeText(file("sim.yaml"), "# rbpf sim: effective configuration\n" + c.toYaml());

    summary.scans = samples.size();
    summary.duration = samples.back().pose.t - samples.front().pose.t;
    summary.relations = rel.size();
    summary.loops = loops.size();
    summary.world_width = world.width;
    summary.world_height = world.height;
    return summary;
}

}  // namespace rbpf::sim
