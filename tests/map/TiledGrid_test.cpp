#include <rbpf/map/TiledGrid.h>

#include <gtest/gtest.h>
#include <mrpt/maps/COccupancyGridMap2D.h>

#include <cmath>
#include <cstdio>
#include <vector>

using rbpf::Pose2;
using rbpf::map::OccupancyUpdate;
using rbpf::map::TiledGrid;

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
    const auto m = g.toMrpt();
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
    const auto m = g.toMrpt();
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
