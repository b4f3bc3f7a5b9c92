#include "MapFixture.h"
#include "TempDir.h"

#include <rbpf/core/Errors.h>
#include <rbpf/export/OctomapExport.h>

#include <gtest/gtest.h>
#include <octomap/OcTree.h>

#include <cmath>
#include <fstream>
#include <iterator>
#include <random>
#include <sstream>

using rbpf::export_test::smallGrid;
using rbpf::test::TempDir;

namespace {
struct VoxelCount {
    long occupied = 0;
    long free = 0;
};

// Leaves may be pruned into bigger cubes: count them in voxels of the finest size.
VoxelCount countVoxels(const octomap::OcTree& tree) {
    VoxelCount c;
    const double res = tree.getResolution();
    for (auto it = tree.begin_leafs(); it != tree.end_leafs(); ++it) {
        const long n = std::lround(std::pow(it.getSize() / res, 3));
        (tree.isNodeOccupied(*it) ? c.occupied : c.free) += n;
    }
    return c;
}
// The file OctoMap itself writes for the extruded grid: a voxel set per cell into an OcTree,
// written by writeBinary (which makes the tree maximum-likelihood and prunes it first).
std::string octomapsOwnFile(const rbpf::map::GridCells& grid, int layers) {
    const rbpf::exporter::GreyImage image = rbpf::exporter::rasterizeMap(grid);
    const double res = static_cast<double>(grid.resolution);
    octomap::OcTree tree(res);
    for (int row = 0; row < image.height; ++row) {
        const int cy = image.height - 1 - row;
        const double y = static_cast<double>(grid.idx2y(static_cast<std::size_t>(cy)));
        for (int cx = 0; cx < image.width; ++cx) {
            const std::uint8_t grey = image.at(row, cx);
            const double x = static_cast<double>(grid.idx2x(static_cast<std::size_t>(cx)));
            if (grey == rbpf::exporter::kGreyFree)
                tree.setNodeValue(x, y, 0.5 * res, tree.getClampingThresMinLog(), true);
            else if (grey == rbpf::exporter::kGreyOccupied)
                for (int k = 0; k < layers; ++k)
                    tree.setNodeValue(x, y, (k + 0.5) * res, tree.getClampingThresMaxLog(), true);
        }
    }
    tree.updateInnerOccupancy();
    std::ostringstream out;
    EXPECT_TRUE(tree.writeBinary(out));
    return out.str();
}

std::string fileText(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// A grid of free and occupied rectangles (large enough to prune into big cubes) over unknown
// space, with single cells of every state scattered through it.
mrpt::maps::COccupancyGridMap2D blockyGrid(float x_min, float y_min, float res, int nx, int ny,
                                           unsigned seed) {
    mrpt::maps::COccupancyGridMap2D grid(x_min, x_min + res * static_cast<float>(nx), y_min,
                                         y_min + res * static_cast<float>(ny), res);
    std::mt19937 rng(seed);
    const auto fill = [&](float p_free) {
        std::uniform_int_distribution<int> ux(0, static_cast<int>(grid.getSizeX()) - 1);
        std::uniform_int_distribution<int> uy(0, static_cast<int>(grid.getSizeY()) - 1);
        std::uniform_int_distribution<int> side(1, 40);
        const int x0 = ux(rng), y0 = uy(rng), w = side(rng), h = side(rng);
        for (int cx = x0; cx < std::min<int>(x0 + w, grid.getSizeX()); ++cx)
            for (int cy = y0; cy < std::min<int>(y0 + h, grid.getSizeY()); ++cy)
                grid.setCell(cx, cy, p_free);
    };
    for (int i = 0; i < 6; ++i) fill(1.0f);
    for (int i = 0; i < 4; ++i) fill(0.0f);
    for (int i = 0; i < 3; ++i) fill(0.5f);
    std::uniform_int_distribution<int> ux(0, static_cast<int>(grid.getSizeX()) - 1);
    std::uniform_int_distribution<int> uy(0, static_cast<int>(grid.getSizeY()) - 1);
    const float states[] = {0.0f, 0.5f, 1.0f};
    for (int i = 0; i < 200; ++i) grid.setCell(ux(rng), uy(rng), states[i % 3]);
    return grid;
}
}  // namespace

TEST(OctomapExport, WritesTheFileOctomapWritesForTheSameVoxels) {
    struct Case {
        float x_min, y_min, res;
        int nx, ny;
        double column_height;
    };
    // Origins on and off the voxel grid, on both sides of zero; 1, 3 and 20 layers; a map wider
    // than tall and one taller than wide.
    const Case cases[] = {{-0.5f, -0.2f, 0.1f, 10, 8, 0.3},
                          {-3.21f, 1.07f, 0.05f, 150, 90, 1.0},
                          {12.34f, -40.5f, 0.05f, 64, 200, 0.05},
                          {-100.0f, -100.0f, 0.25f, 97, 33, 0.5},
                          {0.0f, 0.0f, 0.05f, 256, 256, 1.0}};
    TempDir dir;
    unsigned seed = 1;
    for (const Case& c : cases) {
        SCOPED_TRACE("grid at (" + std::to_string(c.x_min) + ", " + std::to_string(c.y_min) + ")");
        const auto grid = blockyGrid(c.x_min, c.y_min, c.res, c.nx, c.ny, seed++);
        rbpf::exporter::OctomapParams params;
        params.column_height = c.column_height;
        const std::string p = dir.file("map.bt");
        rbpf::exporter::writeOctomap(rbpf::map::toGridCells(grid), p, params);
        const int layers = std::max(1, static_cast<int>(std::lround(c.column_height / c.res)));
        const std::string expected = octomapsOwnFile(rbpf::map::toGridCells(grid), layers);
        ASSERT_GT(expected.size(), 200u);
        EXPECT_TRUE(fileText(p) == expected)
            << "file of " << fileText(p).size() << " bytes, OctoMap's " << expected.size();
    }
    // The small grid too, and a grid with nothing known (OctoMap writes an empty tree).
    const std::string p = dir.file("small.bt");
    rbpf::exporter::writeOctomap(smallGrid(), p);
    EXPECT_EQ(fileText(p), octomapsOwnFile(smallGrid(), 10));
    const mrpt::maps::COccupancyGridMap2D unknown(-1.0f, 1.0f, -1.0f, 1.0f, 0.1f);
    rbpf::exporter::writeOctomap(rbpf::map::toGridCells(unknown), p);
    EXPECT_EQ(fileText(p), octomapsOwnFile(rbpf::map::toGridCells(unknown), 10));
}

TEST(OctomapExport, ExtrudesOccupiedCellsIntoColumns) {
    TempDir dir;
    const std::string p = dir.file("map.bt");
    rbpf::exporter::OctomapParams params;
    params.column_height = 0.3;  // 3 voxels of 0.1 m
    rbpf::exporter::writeOctomap(smallGrid(), p, params);

    octomap::OcTree tree(0.5);
    ASSERT_TRUE(tree.readBinary(p));
    EXPECT_NEAR(tree.getResolution(), 0.1, 1e-6);
    const VoxelCount c = countVoxels(tree);
    EXPECT_EQ(c.occupied, 3 * rbpf::export_test::kOccupiedCells);
    EXPECT_EQ(c.free, rbpf::export_test::kFreeCells);

    // Cell (2,1) has its centre at (-0.25, -0.05): occupied from the floor to 0.3 m, nothing above.
    const auto* low = tree.search(-0.25, -0.05, 0.05);
    const auto* high = tree.search(-0.25, -0.05, 0.25);
    ASSERT_NE(low, nullptr);
    ASSERT_NE(high, nullptr);
    EXPECT_TRUE(tree.isNodeOccupied(low));
    EXPECT_TRUE(tree.isNodeOccupied(high));
    EXPECT_EQ(tree.search(-0.25, -0.05, 0.35), nullptr);
    // Free cell (7,6) at (0.25, 0.45): free at the floor only.
    const auto* floor = tree.search(0.25, 0.45, 0.05);
    ASSERT_NE(floor, nullptr);
    EXPECT_FALSE(tree.isNodeOccupied(floor));
    EXPECT_EQ(tree.search(0.25, 0.45, 0.15), nullptr);
    // An unknown cell stays unknown.
    EXPECT_EQ(tree.search(-0.45, 0.55, 0.05), nullptr);
}

TEST(OctomapExport, BadParametersAndPaths) {
    rbpf::exporter::OctomapParams params;
    params.column_height = 0.0;
    TempDir dir;
    EXPECT_THROW(rbpf::exporter::writeOctomap(smallGrid(), dir.file("m.bt"), params),
                 rbpf::ConfigError);
    EXPECT_THROW(rbpf::exporter::writeOctomap(smallGrid(), "/nonexistent-dir/m.bt"), rbpf::IoError);
    // More layers than an OctoMap has keys above the floor.
    params.column_height = 1e4;
    EXPECT_THROW(rbpf::exporter::writeOctomap(smallGrid(), dir.file("m.bt"), params),
                 rbpf::ConfigError);
    // A map beyond OctoMap's keys (32768 voxels either side of the origin: 3276.8 m at 0.1 m)
    // is refused, not cut.
    const mrpt::maps::COccupancyGridMap2D far(3270.0f, 3290.0f, 0.0f, 1.0f, 0.1f);
    EXPECT_THROW(rbpf::exporter::writeOctomap(rbpf::map::toGridCells(far), dir.file("far.bt")),
                 rbpf::IoError);
}
