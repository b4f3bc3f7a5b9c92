// Per-cell endpoint means of TiledGrid (hit_means), the map side of lf_hit_means.
#include <rbpf/map/TiledGrid.h>

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

using rbpf::Pose2;
using rbpf::map::OccupancyUpdate;
using rbpf::map::TiledGrid;

namespace {

constexpr double kRes = 0.05;

// One beam from `robot` along its x axis.
void insertBeam(TiledGrid& g, const Pose2& robot, float range) {
    const std::vector<float> ranges{range};
    const std::vector<unsigned char> valid{1};
    g.insertScan(robot, Pose2{}, ranges, valid, 0.0, 0.01, 20.0, 30.0, OccupancyUpdate{});
}

}  // namespace

TEST(TiledGridHitMeans, MeanOfTheEndpointsInACell) {
    TiledGrid g(kRes, true);
    ASSERT_TRUE(g.keepsHitMeans());
    // Endpoints (1.004, 0.013), (1.031, 0.042), (1.046, 0.020): all in cell (20, 0).
    insertBeam(g, {0.0, 0.013, 0.0}, 1.004f);
    insertBeam(g, {0.0, 0.042, 0.0}, 1.031f);
    insertBeam(g, {0.0, 0.020, 0.0}, 1.046f);
    double x = 0, y = 0;
    ASSERT_TRUE(g.hitMean(20, 0, x, y));
    EXPECT_NEAR(x, (1.004 + 1.031 + 1.046) / 3, 1e-5);
    EXPECT_NEAR(y, (0.013 + 0.042 + 0.020) / 3, 1e-5);
    // Cells the beams crossed hold no mean; free space is not a hit.
    EXPECT_FALSE(g.hitMean(10, 0, x, y));
    EXPECT_FALSE(g.hitMean(21, 0, x, y));
}

TEST(TiledGridHitMeans, NegativeCellsAndBeyondTheUsableRange) {
    TiledGrid g(kRes, true);
    insertBeam(g, {0.0, -0.0371, M_PI}, 2.0f);  // endpoint (-2.0, -0.0371), cell (-40, -1)
    double x = 0, y = 0;
    ASSERT_TRUE(g.hitMean(-40, -1, x, y));
    EXPECT_NEAR(x, -2.0, 1e-5);
    EXPECT_NEAR(y, -0.0371, 1e-5);
    // A beam longer than the usable range (20 m) marks free space only: no mean at its end.
    insertBeam(g, {0.0, 0.0, 0.0}, 25.0f);
    EXPECT_FALSE(g.hitMean(g.cellX(20.0 - 1e-6), 0, x, y));
}

TEST(TiledGridHitMeans, KeepsMovingAfterTheCountCap) {
    TiledGrid g(kRes, true);
    for (std::uint32_t i = 0; i < TiledGrid::kMeanCount + 500; ++i)
        insertBeam(g, {0.0, 0.01, 0.0}, 1.01f);
    for (std::uint32_t i = 0; i < 3 * TiledGrid::kMeanCount; ++i)
        insertBeam(g, {0.0, 0.04, 0.0}, 1.04f);
    double x = 0, y = 0;
    ASSERT_TRUE(g.hitMean(20, 0, x, y));
    // An exact mean would sit near 1.030 (3072 of 4596 at 1.04); the capped one follows the
    // recent endpoints: (1 - 1/1024)^3072 of the way back to the old value.
    const double left = 0.03 * std::pow(1.0 - 1.0 / TiledGrid::kMeanCount, 3072.0);
    EXPECT_NEAR(x, 1.04 - left, 2e-5);
    EXPECT_NEAR(y, 0.04 - left, 2e-5);
}

TEST(TiledGridHitMeans, CopyOnWriteAndMemory) {
    TiledGrid a(kRes, true);
    insertBeam(a, {0.0, 0.01, 0.0}, 1.01f);
    TiledGrid b = a;
    const std::size_t shared = TiledGrid::sharedBytes({&a, &b});
    EXPECT_LT(shared + sizeof(TiledGrid::MeanTile), a.bytes() + b.bytes())
        << "a copy shares the mean tile";
    insertBeam(b, {0.0, 0.04, 0.0}, 1.04f);
    double ax = 0, ay = 0, bx = 0, by = 0;
    ASSERT_TRUE(a.hitMean(20, 0, ax, ay));
    ASSERT_TRUE(b.hitMean(20, 0, bx, by));
    EXPECT_NEAR(ax, 1.01, 1e-6) << "writing the copy must not change the original";
    EXPECT_NEAR(bx, 1.025, 1e-6);
    EXPECT_NEAR(by, 0.025, 1e-6);
    EXPECT_GE(TiledGrid::sharedBytes({&a, &b}), shared + sizeof(TiledGrid::MeanTile))
        << "the written mean tile was cloned, and is counted";
    // A grid without means has none, the same log-odds, and is smaller by the mean tile.
    TiledGrid plain(kRes);
    insertBeam(plain, {0.0, 0.01, 0.0}, 1.01f);
    EXPECT_FALSE(plain.keepsHitMeans());
    EXPECT_FALSE(plain.hitMean(20, 0, ax, ay));
    EXPECT_EQ(plain.raw(20, 0), a.raw(20, 0));
    EXPECT_GE(a.bytes(), plain.bytes() + sizeof(TiledGrid::MeanTile));
}
