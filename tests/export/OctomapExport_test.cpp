#include "MapFixture.h"
#include "TempDir.h"

#include <rbpf/core/Errors.h>
#include <rbpf/export/OctomapExport.h>

#include <gtest/gtest.h>
#include <octomap/OcTree.h>

#include <cmath>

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
}  // namespace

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
}
