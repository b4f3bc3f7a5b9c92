#include <rbpf/map/TiledGrid.h>
#include <rbpf/mrpt/Grids.h>

#include <gtest/gtest.h>
#include <mrpt/maps/COccupancyGridMap2D.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <random>
#include <set>
#include <utility>
#include <vector>

using rbpf::Pose2;
using rbpf::map::OccupancyUpdate;
using rbpf::map::TiledGrid;
using rbpf::map::toMrptGrid;

namespace {

constexpr double kRes = 0.05;

// A single beam along the sensor's x axis.
void insertBeam(TiledGrid& g, const Pose2& robot, float range, bool valid, double usable,
                double sensor_max = 10.0) {
    const std::vector<float> ranges{range};
    const std::vector<unsigned char> flags{static_cast<unsigned char>(valid ? 1 : 0)};
    g.insertScan(robot, Pose2{}, ranges, flags, 0.0, 0.01, usable, sensor_max, OccupancyUpdate{});
}

}  // namespace

TEST(TiledGrid, UnknownCellsReadZero) {
    TiledGrid g(kRes);
    EXPECT_EQ(g.raw(0, 0), 0);
    EXPECT_EQ(g.raw(-1000, 5000), 0);
    EXPECT_EQ(g.tileCount(), 0u);
    EXPECT_FALSE(g.occupied(3, 3));
}

TEST(TiledGrid, AddLogOddsClampsAndGrowsInAnyDirection) {
    TiledGrid g(kRes);
    g.addLogOdds(5, 5, 2.0, 3.0);
    EXPECT_NEAR(g.logOdds(5, 5), 2.0, 1e-3);
    g.addLogOdds(5, 5, 2.0, 3.0);
    EXPECT_NEAR(g.logOdds(5, 5), 3.0, 1e-3);
    g.addLogOdds(-200, -70, -1.0, 3.0);
    g.addLogOdds(300, 90, 0.5, 3.0);
    EXPECT_NEAR(g.logOdds(5, 5), 3.0, 1e-3) << "growing must keep existing cells";
    EXPECT_NEAR(g.logOdds(-200, -70), -1.0, 1e-3);
    EXPECT_NEAR(g.logOdds(300, 90), 0.5, 1e-3);
    EXPECT_EQ(g.tileCount(), 3u);
}

TEST(TiledGrid, CopySharesTilesAndWriteClonesOnlyOneTile) {
    TiledGrid a(kRes);
    for (int t = 0; t < 4; ++t) a.addLogOdds(t * TiledGrid::kTileSize, 0, 1.0, 5.0);
    ASSERT_EQ(a.tileCount(), 4u);
    TiledGrid b = a;
    for (int t = 0; t < 4; ++t) EXPECT_TRUE(a.sharesTileWith(b, t * TiledGrid::kTileSize, 0));
    EXPECT_EQ(TiledGrid::sharedBytes({&a, &b}),
              4 * sizeof(TiledGrid::Tile) + 2 * (a.bytes() - 4 * sizeof(TiledGrid::Tile)));

    b.addLogOdds(TiledGrid::kTileSize + 1, 1, 2.0, 5.0);  // inside tile 1
    EXPECT_TRUE(a.sharesTileWith(b, 0, 0));
    EXPECT_FALSE(a.sharesTileWith(b, TiledGrid::kTileSize, 0));
    EXPECT_TRUE(a.sharesTileWith(b, 2 * TiledGrid::kTileSize, 0));
    EXPECT_TRUE(a.sharesTileWith(b, 3 * TiledGrid::kTileSize, 0));
    EXPECT_EQ(a.raw(TiledGrid::kTileSize + 1, 1), 0) << "the original must be unchanged";
    EXPECT_NEAR(b.logOdds(TiledGrid::kTileSize + 1, 1), 2.0, 1e-3);
    EXPECT_NEAR(b.logOdds(TiledGrid::kTileSize, 0), 1.0, 1e-3) << "the clone keeps the rest";
    EXPECT_EQ(TiledGrid::sharedBytes({&a, &b}) - TiledGrid::sharedBytes({&a}),
              sizeof(TiledGrid::Tile) + b.bytes() - 4 * sizeof(TiledGrid::Tile));

    // A sole owner writes in place: no new tile.
    const auto* before = b.tileOf(0, 0);
    TiledGrid c(kRes);
    c = b;
    c = TiledGrid(kRes);  // drop the extra owner again
    a = TiledGrid(kRes);
    b.addLogOdds(1, 1, 1.0, 5.0);
    EXPECT_EQ(b.tileOf(0, 0), before);
}

// The rays of a scan enter the tiles around the sensor again and again; on a copy, the first
// entry must clone each shared tile and every later ray must write that clone: the copy ends as
// a grid that never shared anything, and the original keeps its cells.
TEST(TiledGrid, AScanOnACopyWritesItsOwnCloneOfEverySharedTileItCrosses) {
    // Long beams all round, across hundreds of tiles.
    std::vector<float> ranges(720);
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> range(0.5f, 25.0f);
    for (float& r : ranges) r = range(rng);
    const std::vector<unsigned char> valid(ranges.size(), 1);
    const auto scan = [&](TiledGrid& g, const Pose2& robot) {
        g.insertScan(robot, Pose2{}, ranges, valid, -M_PI, M_PI / 360, 30.0, 30.0,
                     OccupancyUpdate{});
    };
    const Pose2 first{0.3, -0.2, 0.1}, second{0.9, 0.4, 1.7};
    TiledGrid original(kRes);
    scan(original, first);
    std::vector<std::int16_t> before;  // the original's cells, by value
    for (int cy = -540; cy < 540; ++cy)
        for (int cx = -540; cx < 540; ++cx) before.push_back(original.raw(cx, cy));
    TiledGrid copy = original;
    scan(copy, second);
    TiledGrid alone(kRes);  // the same two scans, nothing shared
    scan(alone, first);
    scan(alone, second);
    int changed = 0;
    std::size_t n = 0;
    for (int cy = -540; cy < 540; ++cy)
        for (int cx = -540; cx < 540; ++cx) {
            ASSERT_EQ(copy.raw(cx, cy), alone.raw(cx, cy)) << "cell " << cx << ", " << cy;
            ASSERT_EQ(copy.occupied(cx, cy), alone.occupied(cx, cy));
            ASSERT_EQ(original.raw(cx, cy), before[n++]) << "cell " << cx << ", " << cy;
            if (copy.raw(cx, cy) != original.raw(cx, cy)) {
                ++changed;
                ASSERT_FALSE(copy.sharesTileWith(original, cx, cy));
            }
        }
    EXPECT_GT(changed, 10000);
    EXPECT_GT(copy.tileCount(), 512u);
}

TEST(TiledGrid, RayCastingMarksFreeCellsAndOccupiedEndpoint) {
    TiledGrid g(kRes);
    const Pose2 robot{0.025, 0.025, 0.0};  // centre of cell (0, 0)
    insertBeam(g, robot, 1.0f, true, 5.0);
    // Endpoint x = 1.025 m -> cell 20.
    for (int cx = 0; cx < 20; ++cx) EXPECT_NEAR(g.logOdds(cx, 0), -0.2, 1e-3) << "cx=" << cx;
    EXPECT_NEAR(g.logOdds(20, 0), 0.85, 1e-3);
    EXPECT_TRUE(g.occupied(20, 0));
    EXPECT_EQ(g.raw(21, 0), 0);
    EXPECT_EQ(g.raw(10, 1), 0);
    EXPECT_EQ(g.raw(10, -1), 0);
}

TEST(TiledGrid, RayCastingDiagonalBeamIsConnected) {
    TiledGrid g(kRes);
    const std::vector<float> ranges{2.0f};
    const std::vector<unsigned char> valid{1};
    g.insertScan({0.025, 0.025, 0.0}, Pose2{}, ranges, valid, M_PI / 4, 0.01, 5.0, 10.0, {});
    const int end = static_cast<int>(std::floor((0.025 + 2.0 * std::cos(M_PI / 4)) / kRes));
    EXPECT_TRUE(g.occupied(end, end));
    for (int c = 0; c < end; ++c) EXPECT_LT(g.raw(c, c), 0) << c;
}

TEST(TiledGrid, EveryBeamFreesTheCellsOfItsBresenhamLineAndMarksItsEnd) {
    // Single beams in 720 directions and three lengths, from a sensor off the cell centres; the
    // cells a beam changes are those of the 8-connected line walked step by step to its end.
    const Pose2 robot{0.0131, -0.0217, 0.0};
    for (const float range : {0.07f, 0.93f, 2.61f})
        for (int k = 0; k < 720; ++k) {
            const double a = -M_PI + k * (M_PI / 360.0);
            TiledGrid g(kRes);
            const std::vector<float> ranges{range};
            const std::vector<unsigned char> valid{1};
            g.insertScan({robot.x, robot.y, a}, Pose2{}, ranges, valid, 0.0, 0.01, 5.0, 10.0, {});
            const int x0 = g.cellX(robot.x), y0 = g.cellY(robot.y);
            const int x1 = g.cellX(robot.x + range * std::cos(a));
            const int y1 = g.cellY(robot.y + range * std::sin(a));
            std::set<std::pair<int, int>> line;
            int x = x0, y = y0, err = std::abs(x1 - x0) - std::abs(y1 - y0);
            while (!(x == x1 && y == y1)) {
                line.insert({x, y});
                const int e2 = 2 * err;
                if (e2 >= -std::abs(y1 - y0)) {
                    err -= std::abs(y1 - y0);
                    x += x0 < x1 ? 1 : -1;
                }
                if (e2 <= std::abs(x1 - x0)) {
                    err += std::abs(x1 - x0);
                    y += y0 < y1 ? 1 : -1;
                }
            }
            ASSERT_TRUE(g.occupied(x1, y1)) << "range " << range << ", direction " << k;
            for (int cy = y0 - 60; cy <= y0 + 60; ++cy)
                for (int cx = x0 - 60; cx <= x0 + 60; ++cx) {
                    if (cx == x1 && cy == y1) continue;
                    const bool on_line = line.count({cx, cy}) > 0;
                    ASSERT_EQ(g.raw(cx, cy) < 0, on_line)
                        << "cell (" << cx << ", " << cy << "), range " << range << ", direction "
                        << k;
                    if (!on_line) {
                        ASSERT_EQ(g.raw(cx, cy), 0);
                    }
                }
        }
}

TEST(TiledGrid, OccupiedBitsFollowTheCellsThroughScansThatFlipThem) {
    // Scans from poses around a room, so cells go from free to occupied and back many times,
    // also saturating; every tile's occupied bits must stay those of its cells.
    TiledGrid g(kRes);
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> pos(-1.0, 1.0), ang(-M_PI, M_PI), len(0.2, 3.0);
    OccupancyUpdate update;
    for (int scan = 0; scan < 300; ++scan) {
        std::vector<float> ranges(90);
        std::vector<unsigned char> valid(90, 1);
        for (auto& r : ranges) r = static_cast<float>(len(rng));
        g.insertScan({pos(rng), pos(rng), ang(rng)}, Pose2{}, ranges, valid, -M_PI / 2, M_PI / 90,
                     5.0, 10.0, update);
    }
    int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
    ASSERT_TRUE(g.bounds(x0, y0, x1, y1));
    long occupied = 0, free = 0;
    for (int cy = y0; cy < y1; ++cy)
        for (int cx = x0; cx < x1; ++cx) {
            const TiledGrid::Tile* t = g.tileOf(cx, cy);
            if (!t) continue;
            const int i = TiledGrid::index(cx, cy);
            const bool bit = (t->occupied[static_cast<std::size_t>(i >> TiledGrid::kTileBits)] >>
                              (i & (TiledGrid::kTileSize - 1))) &
                             1u;
            ASSERT_EQ(bit, g.raw(cx, cy) > 0) << "cell (" << cx << ", " << cy << ")";
            (g.raw(cx, cy) > 0 ? occupied : free) += g.raw(cx, cy) != 0 ? 1 : 0;
        }
    EXPECT_GT(occupied, 1000);
    EXPECT_GT(free, 1000);
}

TEST(TiledGrid, LongAndNoReturnBeamsMarkFreeSpaceOnlyUpToUsableRange) {
    TiledGrid g(kRes);
    const Pose2 robot{0.025, 0.025, 0.0};
    insertBeam(g, robot, 4.0f, true, 2.0);  // valid but beyond usable: free to 2 m
    EXPECT_LT(g.raw(39, 0), 0);
    EXPECT_LT(g.raw(40, 0), 0);  // 2.025 m -> cell 40, free (no hit)
    EXPECT_EQ(g.raw(41, 0), 0);
    EXPECT_EQ(g.raw(80, 0), 0);
    for (int cx = 0; cx <= 90; ++cx) EXPECT_FALSE(g.occupied(cx, 0));

    TiledGrid h(kRes);
    insertBeam(h, robot, 10.0f, false, 3.0, 10.0);  // max-range reading without a return
    EXPECT_LT(h.raw(59, 0), 0);
    EXPECT_EQ(h.raw(62, 0), 0);
    for (int cx = 0; cx <= 200; ++cx) EXPECT_FALSE(h.occupied(cx, 0));

    TiledGrid e(kRes);
    insertBeam(e, robot, 0.5f, false, 3.0, 10.0);  // an invalid short beam carries nothing
    EXPECT_EQ(e.tileCount(), 0u);
}

TEST(TiledGrid, SensorPoseOnRobotIsApplied) {
    TiledGrid g(kRes);
    const std::vector<float> ranges{1.0f};
    const std::vector<unsigned char> valid{1};
    // Robot at the origin facing +y, sensor 0.5 m ahead of it looking along the robot's x.
    g.insertScan({0.025, 0.025, M_PI / 2}, {0.5, 0.0, 0.0}, ranges, valid, 0.0, 0.01, 5.0, 10.0,
                 {});
    EXPECT_TRUE(g.occupied(0, 30));  // y = 0.025 + 1.5
}

TEST(TiledGrid, ConvertsToMrptWithSameResolutionAndCells) {
    TiledGrid g(kRes);
    g.addLogOdds(10, -3, 2.0, 5.0);
    g.addLogOdds(-40, 50, -2.0, 5.0);
    const auto m = toMrptGrid(g.toCells());
    ASSERT_TRUE(m);
    EXPECT_NEAR(m->getResolution(), kRes, 1e-6);
    int x0, y0, x1, y1;
    ASSERT_TRUE(g.bounds(x0, y0, x1, y1));
    EXPECT_EQ(static_cast<int>(m->getSizeX()), x1 - x0);
    EXPECT_EQ(static_cast<int>(m->getSizeY()), y1 - y0);
    const auto centre = [](int c) { return static_cast<float>((c + 0.5) * kRes); };
    // MRPT cells hold the probability of being free.
    EXPECT_NEAR(m->getPos(centre(10), centre(-3)), 1.0 / (1.0 + std::exp(2.0)), 0.02);
    EXPECT_NEAR(m->getPos(centre(-40), centre(50)), 1.0 / (1.0 + std::exp(-2.0)), 0.02);
    EXPECT_NEAR(m->getPos(centre(11), centre(-3)), 0.5, 0.01);
}

TEST(TiledGrid, ConvertsEveryCellOfAScannedGridToMrpt) {
    // A fan of beams around (1, 1) and a lone cell far off: the MRPT box spans tiles that are
    // allocated, cut by the box's edges, and never written between them.
    TiledGrid g(kRes);
    std::vector<float> ranges(181);
    for (std::size_t k = 0; k < ranges.size(); ++k)
        ranges[k] = 1.0f + 3.0f * static_cast<float>(k % 7) / 7.0f;
    const std::vector<unsigned char> valid(ranges.size(), 1);
    g.insertScan({1.0, 1.0, 0.3}, Pose2{}, ranges, valid, -M_PI / 2, M_PI / 180, 30.0, 30.0, {});
    g.addLogOdds(-150, 170, 1.5, 3.5);
    const auto m = toMrptGrid(g.toCells());
    ASSERT_TRUE(m);
    using Cell = mrpt::maps::COccupancyGridMap2D::cellType;
    int known = 0, unknown = 0;
    for (int j = 0; j < static_cast<int>(m->getSizeY()); ++j)
        for (int i = 0; i < static_cast<int>(m->getSizeX()); ++i) {
            const int cx = g.cellX(m->idx2x(i)), cy = g.cellY(m->idx2y(j));
            const auto p_free = static_cast<float>(1.0 / (1.0 + std::exp(g.logOdds(cx, cy))));
            const Cell expected = mrpt::maps::COccupancyGridMap2D::p2l(p_free);
            ASSERT_EQ(m->getRow(j)[i], expected) << "MRPT cell " << i << ", " << j;
            ++(g.raw(cx, cy) != 0 ? known : unknown);
        }
    std::printf("%d known and %d unknown cells compared\n", known, unknown);
    EXPECT_GT(known, 1000);
    EXPECT_GT(unknown, 10000);
}
