#include <rbpf/sim/RobotPath.h>
#include <rbpf/sim/World.h>
#include <rbpf/sim/WorldGenerator.h>

#include <rbpf/core/Errors.h>

#include <mrpt/io/CFileGZOutputStream.h>
#include <mrpt/maps/COccupancyGridMap2D.h>
#include <mrpt/serialization/CArchive.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <deque>

#include "TempDir.h"

namespace rbpf::sim {
namespace {

TEST(World, ImageIsReadNorthUpWithDarkAsWalls) {
    rbpf::test::TempDir dir;
    // 4 x 3 binary PGM: a black pixel at the top-left corner only.
    std::string pgm = "P5\n4 3\n255\n";
    for (int i = 0; i < 12; ++i) pgm += static_cast<char>(i == 0 ? 0 : 255);
    const World w = loadWorldImage(dir.write("plan.pgm", pgm), 0.1, 1.0, 2.0);
    ASSERT_EQ(w.width, 4);
    ASSERT_EQ(w.height, 3);
    EXPECT_TRUE(w.isOccupied(0, 2)) << "top row of the image = largest y";
    EXPECT_FALSE(w.isOccupied(0, 0));
    EXPECT_TRUE(w.isOccupiedAt(1.05, 2.25));
    EXPECT_FALSE(w.isOccupiedAt(1.15, 2.25));
    EXPECT_THROW(loadWorldImage(dir.file("missing.png"), 0.1), IoError);
    EXPECT_THROW(loadWorldImage(dir.file("plan.pgm"), 0.0), ConfigError);
}

TEST(World, MapYamlIsReadAndItsErrorsNameTheFile) {
    rbpf::test::TempDir dir;
    std::string pgm = "P5\n2 2\n255\n";
    pgm += std::string{'\0', '\xff', '\xff', '\xff'};
    dir.write("m.pgm", pgm);
    const World w = loadWorldMapYaml(
        dir.write("m.yaml", "image: m.pgm\nresolution: 0.5\norigin: [1.0, 2.0, 0.0]\n"));
    EXPECT_EQ(w.width, 2);
    EXPECT_TRUE(w.isOccupiedAt(1.25, 2.75));
    const auto message = [&](const std::string& name, const std::string& text) {
        const std::string path = dir.write(name, text);
        try {
            loadWorldMapYaml(path);
        } catch (const IoError& e) {
            return std::string(e.what());
        }
        return std::string("accepted");
    };
    EXPECT_EQ(message("dup.yaml", "image: m.pgm\nresolution: 0.5\nresolution: 1\n"),
              dir.file("dup.yaml") + ":3: not valid YAML: duplicate key (column 1)");
    EXPECT_EQ(message("res.yaml", "image: m.pgm\nresolution: [1]\norigin: [0, 0, 0]\n")
                  .rfind(dir.file("res.yaml") + ": bad map YAML: ", 0),
              0u);
    EXPECT_EQ(message("neg.yaml", "image: m.pgm\nresolution: -1\norigin: [0, 0, 0]\n"),
              dir.file("neg.yaml") + ": resolution must be > 0");
    EXPECT_THROW(loadWorldMapYaml(dir.file("missing.yaml")), IoError);
}

TEST(World, OccupancyGridHasTheWorldsCells) {
    const World w = generateWorld(worldPreset("lab"), 4);
    const auto grid = toOccupancyGrid(w);
    ASSERT_EQ(static_cast<int>(grid->getSizeX()), w.width);
    ASSERT_EQ(static_cast<int>(grid->getSizeY()), w.height);
    for (int cy = 0; cy < w.height; ++cy)
        for (int cx = 0; cx < w.width; ++cx)
            ASSERT_EQ(grid->getCell(cx, cy) < 0.5f, w.isOccupied(cx, cy)) << cx << "," << cy;
}

TEST(World, SerializedGridmapReadsBackAsTheSameWorld) {
    rbpf::test::TempDir dir;
    const World w = generateWorld(worldPreset("lab"), 9);
    {
        mrpt::io::CFileGZOutputStream out(dir.file("lab.gridmap.gz"));
        auto archive = mrpt::serialization::archiveFrom(out);
        archive << *toOccupancyGrid(w);
    }
    const World back = loadWorldGridmap(dir.file("lab.gridmap.gz"));
    EXPECT_EQ(back.width, w.width);
    EXPECT_EQ(back.height, w.height);
    EXPECT_NEAR(back.resolution, w.resolution, 1e-6);
    EXPECT_EQ(back.occupied, w.occupied);
    EXPECT_THROW(loadWorldGridmap(dir.write("junk.gridmap", "not a map")), IoError);
}

TEST(WorldGenerator, PresetsHaveTheirSizesAndSeedsAreReproducible) {
    const World lab = generateWorld(worldPreset("lab"), 1);
    EXPECT_EQ(lab.width, 120);
    EXPECT_EQ(lab.height, 64);
    const World building = generateWorld(worldPreset("building"), 1);
    EXPECT_EQ(building.width, 1200);
    EXPECT_EQ(building.height, 800);
    const World office_a = generateWorld(worldPreset("office"), 42);
    const World office_b = generateWorld(worldPreset("office"), 42);
    const World office_c = generateWorld(worldPreset("office"), 43);
    EXPECT_EQ(office_a.occupied, office_b.occupied);
    EXPECT_NE(office_a.occupied, office_c.occupied);
    EXPECT_THROW(worldPreset("castle"), ConfigError);
}

/// Fraction of the cells at >= clearance from walls that are in the largest 4-connected region.
double largestOpenComponentFraction(const World& w, double clearance) {
    const std::vector<float> clear = clearanceMap(w);
    std::vector<int> label(clear.size(), -1);
    std::size_t open = 0, best = 0;
    for (std::size_t s = 0; s < clear.size(); ++s) {
        if (clear[s] < clearance || label[s] >= 0) continue;
        std::size_t count = 0;
        std::deque<std::size_t> queue{s};
        label[s] = static_cast<int>(s);
        while (!queue.empty()) {
            const std::size_t i = queue.front();
            queue.pop_front();
            ++count;
            const int cx = static_cast<int>(i) % w.width, cy = static_cast<int>(i) / w.width;
            for (const auto& [dx, dy] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}}) {
                if (!w.inside(cx + dx, cy + dy)) continue;
                const std::size_t j = w.index(cx + dx, cy + dy);
                if (clear[j] >= clearance && label[j] < 0) {
                    label[j] = static_cast<int>(s);
                    queue.push_back(j);
                }
            }
        }
        open += count;
        best = std::max(best, count);
    }
    return open ? static_cast<double>(best) / static_cast<double>(open) : 0.0;
}

TEST(WorldGenerator, FreeSpaceIsConnectedAtRobotClearance) {
    for (const std::uint64_t seed : {1u, 2u, 3u}) {
        const World w = generateWorld(worldPreset("office"), seed);
        const double f = largestOpenComponentFraction(w, 0.35);
        EXPECT_GT(f, 0.97) << "seed " << seed << ": largest open region " << f;
    }
}

TEST(RobotPath, ExplorationIsAClosedClearTourOfTheLab) {
    const World w = generateWorld(worldPreset("lab"), 1);
    PathParams p;
    const auto tour = exploreWaypoints(w, p);
    ASSERT_GE(tour.size(), 4u);
    EXPECT_DOUBLE_EQ(tour.front().x, tour.back().x);
    EXPECT_DOUBLE_EQ(tour.front().y, tour.back().y);
    EXPECT_NO_THROW(checkWaypoints(w, tour, "tour"));
    const std::vector<float> clear = clearanceMap(w);
    for (const auto& wp : tour)
        EXPECT_GE(clear[w.index(w.cellX(wp.x), w.cellY(wp.y))], p.clearance - 1e-6);
    // Around the central bench: the tour passes on both sides of it (y below and above).
    double min_y = 1e9, max_y = -1e9;
    for (const auto& wp : tour) {
        min_y = std::min(min_y, wp.y);
        max_y = std::max(max_y, wp.y);
    }
    EXPECT_LT(min_y, 1.2);
    EXPECT_GT(max_y, 2.0);
}

// The corridor preset is one out-and-back line: the tour must still reach both ends (it used
// to collapse to its start, and `rbpf sim --world corridor` failed).
TEST(RobotPath, ExplorationOfTheCorridorReachesBothEnds) {
    const World w = generateWorld(worldPreset("corridor"), 1);
    PathParams p;
    const auto tour = exploreWaypoints(w, p);
    ASSERT_GE(tour.size(), 3u);
    EXPECT_NO_THROW(checkWaypoints(w, tour, "tour"));
    double min_x = 1e9, max_x = -1e9;
    for (const auto& wp : tour) {
        min_x = std::min(min_x, wp.x);
        max_x = std::max(max_x, wp.x);
    }
    EXPECT_LT(min_x, 1.5);  // 12 m long: within 1.5 m of either end wall
    EXPECT_GT(max_x, 10.0);
    EXPECT_NEAR(tour.front().x, tour.back().x, 1e-9);  // and back to the start
}

TEST(RobotPath, SamplesFollowTheWaypointsAtSpeedAndRate) {
    PathParams p;
    p.speed = 0.5;
    p.rate = 10;
    p.turn_rate = 1.0;
    p.start_time = 100.0;
    const std::vector<Waypoint> square{{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0, 0}};
    const auto one = samplePath(square, p);
    // 4 m at 0.5 m/s + 3 turns of pi/2 at 1 rad/s = 8 + 4.712 s: 128 samples.
    ASSERT_EQ(one.size(), 128u);
    EXPECT_DOUBLE_EQ(one[0].pose.t, 100.0);
    EXPECT_NEAR(one[1].pose.t, 100.1, 1e-12);
    EXPECT_NEAR(one[0].pose.pose.theta, 0.0, 1e-12);
    EXPECT_NEAR(one[1].pose.pose.x, 0.05, 1e-12);
    EXPECT_NEAR(one[20].pose.pose.x, 1.0, 1e-12);
    for (const auto& s : one) {  // on the square's sides
        const double x = s.pose.pose.x, y = s.pose.pose.y;
        const double d = std::min({std::abs(y), std::abs(x - 1), std::abs(y - 1), std::abs(x)});
        EXPECT_LT(d, 1e-9);
    }
    // The pieces compose to the true motion.
    for (std::size_t k = 1; k < one.size(); ++k) {
        Pose2 acc = one[k - 1].pose.pose;
        for (const auto& piece : one[k].pieces) acc = acc.oplus(piece);
        EXPECT_NEAR(acc.x, one[k].pose.pose.x, 1e-9);
        EXPECT_NEAR(acc.y, one[k].pose.pose.y, 1e-9);
        EXPECT_NEAR(wrapAngle(acc.theta - one[k].pose.pose.theta), 0.0, 1e-9);
    }
    p.laps = 3;
    const auto three = samplePath(square, p);
    // Each further lap adds a turn back to the first heading: 3 x (12.712 s) + 2 x 1.571 s.
    EXPECT_EQ(three.size(),
              static_cast<std::size_t>(std::floor((3 * (8 + 1.5 * M_PI) + M_PI) * 10)) + 1);
    p.laps = 0;
    EXPECT_THROW(samplePath(square, p), ConfigError);
}

// A round robot against one wall cell, [1.0, 1.1) x [1.0, 1.1) at 0.1 m.
TEST(World, DiscHitsWallWhenItOverlapsAWallCellOrLeavesTheRaster) {
    World w(20, 20, 0.1);
    w.set(10, 10, true);
    EXPECT_TRUE(discHitsWall(w, 1.05, 1.05, 0.01));   // inside the cell
    EXPECT_TRUE(discHitsWall(w, 0.85, 1.05, 0.151));  // 0.15 m from its left side
    EXPECT_FALSE(discHitsWall(w, 0.85, 1.05, 0.149));
    // Diagonal from the corner (1.1, 1.1): sqrt(0.1^2 + 0.1^2) = 0.1414 m.
    EXPECT_TRUE(discHitsWall(w, 1.2, 1.2, 0.142));
    EXPECT_FALSE(discHitsWall(w, 1.2, 1.2, 0.141));
    EXPECT_TRUE(discHitsWall(w, 0.1, 1.0, 0.2)) << "the raster's edge is a wall";
    EXPECT_FALSE(discHitsWall(w, 0.3, 0.5, 0.2));
}

TEST(RobotPath, CheckWaypointsWithARadiusKeepsTheWholeRobotOffTheWalls) {
    World w(40, 20, 0.1);                 // 4 x 2 m, walled by the raster's edge
    w.fillBox(2.0, 0.0, 2.1, 0.9, true);  // cells [2.0, 2.1) x [0, 0.9): a wall from the bottom
    // 0.15 m above the wall's top: clear for the centre, not for a 0.176 m robot.
    const std::vector<Waypoint> tour = {{0.5, 1.05}, {3.5, 1.05}};
    EXPECT_NO_THROW(checkWaypoints(w, tour, "tour"));
    EXPECT_NO_THROW(checkWaypoints(w, tour, "tour", 0.14));
    try {
        checkWaypoints(w, tour, "simulation.waypoints", 0.176);
        FAIL() << "no ConfigError";
    } catch (const ConfigError& e) {
        EXPECT_STREQ(e.what(),
                     "simulation.waypoints: the segment from waypoint 1 to waypoint 2 comes closer "
                     "to a wall than the robot's radius, 0.176 m");
    }
    try {
        checkWaypoints(w, {{0.1, 1.0}, {1.0, 1.0}}, "tour", 0.176);
        FAIL() << "no ConfigError";
    } catch (const ConfigError& e) {
        EXPECT_STREQ(e.what(),
                     "tour: the robot at waypoint 1 (0.1, 1) comes closer to a wall than the "
                     "robot's radius, 0.176 m");
    }
}

}  // namespace
}  // namespace rbpf::sim
