// GridCells holds what MRPT's COccupancyGridMap2D holds, computed without MRPT: the same
// probability for every cell value, the same cell for every probability, the same geometry
// for every box.
#include <rbpf/core/Errors.h>
#include <rbpf/map/GridCells.h>
#include <rbpf/mrpt/Grids.h>

#include <gtest/gtest.h>
#include <mrpt/maps/COccupancyGridMap2D.h>

#include <cmath>
#include <random>

namespace {

using rbpf::map::GridCells;
using Mrpt = mrpt::maps::COccupancyGridMap2D;

TEST(GridCells, EveryCellValueHasMrptsProbability) {
    for (int v = -128; v <= 127; ++v) {
        const auto cell = static_cast<GridCells::Cell>(v);
        // Bit for bit: the map images classify cells by this float.
        EXPECT_EQ(rbpf::map::cellFreeProbability(cell), Mrpt::l2p(cell)) << "cell value " << v;
    }
}

TEST(GridCells, EveryProbabilityHasMrptsCellValue) {
    // Every float step at both ends (where the table's rounding bites) and a dense sweep, plus
    // the probabilities TiledGrid converts (every raw log-odds value).
    std::vector<float> ps;
    for (int i = 0; i <= 200000; ++i) ps.push_back(static_cast<float>(i) / 200000.0f);
    for (float p = 0.0f; p < 1e-3f; p = std::nextafter(p, 1.0f) * 1.001f) ps.push_back(p);
    for (int r = -32768; r <= 32767; ++r)
        ps.push_back(static_cast<float>(1.0 / (1.0 + std::exp(r / 1000.0))));
    for (float p : ps) ASSERT_EQ(rbpf::map::freeProbabilityCell(p), Mrpt::p2l(p)) << "p_free " << p;
}

TEST(GridCells, AnUnknownGridHasTheBoundsAndSizesMrptGivesTheSameBox) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> corner(-300.0f, 300.0f), cells(0.5f, 400.0f);
    const float resolutions[] = {0.01f, 0.025f, 0.05f, 0.07f, 0.1f, 0.3f, 1.0f};
    for (int i = 0; i < 2000; ++i) {
        const float res = resolutions[i % 7];
        const float x0 = corner(rng), y0 = corner(rng);
        const float x1 = x0 + res * cells(rng), y1 = y0 + res * cells(rng);
        const GridCells ours = rbpf::map::unknownGrid(x0, x1, y0, y1, res);
        const Mrpt theirs(x0, x1, y0, y1, res);
        ASSERT_EQ(ours.size_x, theirs.getSizeX()) << i;
        ASSERT_EQ(ours.size_y, theirs.getSizeY()) << i;
        ASSERT_EQ(ours.x_min, theirs.getXMin()) << i;
        ASSERT_EQ(ours.x_max, theirs.getXMax()) << i;
        ASSERT_EQ(ours.y_min, theirs.getYMin()) << i;
        ASSERT_EQ(ours.y_max, theirs.getYMax()) << i;
        ASSERT_EQ(ours.resolution, theirs.getResolution()) << i;
        ASSERT_EQ(ours.cells, theirs.getRawMap()) << i;
        ASSERT_EQ(ours.idx2x(3), theirs.idx2x(3)) << i;
        ASSERT_EQ(ours.x2idx(x0 + 0.7 * (x1 - x0)), theirs.x2idx(x0 + 0.7 * (x1 - x0))) << i;
    }
}

TEST(GridCells, BoundsHalfACellOffRoundAsMrptRoundsThem) {
    // Exactly half-way: MRPT rounds to the even cell (0.25 / 0.5 = 0.5 -> 0, 1.25 -> 2 cells).
    for (float x0 : {0.25f, 0.75f, -0.25f, -0.75f, 1.25f, 2.5f})
        for (float side : {0.5f, 1.25f, 3.75f}) {
            const GridCells ours = rbpf::map::unknownGrid(x0, x0 + side, x0, x0 + side, 0.5f);
            const Mrpt theirs(x0, x0 + side, x0, x0 + side, 0.5f);
            EXPECT_EQ(ours.x_min, theirs.getXMin()) << x0 << " " << side;
            EXPECT_EQ(ours.x_max, theirs.getXMax()) << x0 << " " << side;
            EXPECT_EQ(ours.size_x, theirs.getSizeX()) << x0 << " " << side;
        }
}

TEST(GridCells, ConvertsToMrptsGridAndBackUnchanged) {
    GridCells g = rbpf::map::unknownGrid(-1.05f, 2.0f, 0.3f, 1.1f, 0.05f);
    for (std::size_t i = 0; i < g.cells.size(); ++i)
        g.cells[i] = static_cast<GridCells::Cell>(static_cast<int>(i % 256) - 128);
    const auto mrpt = rbpf::map::toMrptGrid(g);
    EXPECT_EQ(mrpt->getSizeX(), g.size_x);
    EXPECT_EQ(mrpt->getRawMap(), g.cells);
    const GridCells back = rbpf::map::toGridCells(*mrpt);
    EXPECT_EQ(back.cells, g.cells);
    EXPECT_EQ(back.x_min, g.x_min);
    EXPECT_EQ(back.y_max, g.y_max);
}

TEST(GridCells, ABoxOfNoSizeIsRefused) {
    EXPECT_THROW(rbpf::map::unknownGrid(0.0f, 0.0f, 0.0f, 1.0f, 0.05f), rbpf::RuntimeError);
    EXPECT_THROW(rbpf::map::unknownGrid(0.0f, 1.0f, 0.0f, 1.0f, 0.0f), rbpf::RuntimeError);
}

}  // namespace
