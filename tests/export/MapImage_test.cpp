#include "MapFixture.h"
#include "TempDir.h"

#include <rbpf/core/Errors.h>
#include <rbpf/export/MapImage.h>

#include <gtest/gtest.h>
#include <mrpt/containers/yaml.h>

#include <limits>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

using namespace rbpf::exporter;
using rbpf::export_test::smallGrid;
using rbpf::test::TempDir;

namespace {

// Checks the known cells of smallGrid() in an 8-bit image, north up (row = 7 - cy).
void expectKnownCells(const cv::Mat& img) {
    ASSERT_EQ(img.type(), CV_8UC1);
    ASSERT_EQ(img.cols, 10);
    ASSERT_EQ(img.rows, 8);
    EXPECT_EQ(img.at<std::uint8_t>(7 - 1, 2), kGreyOccupied);
    EXPECT_EQ(img.at<std::uint8_t>(7 - 3, 5), kGreyOccupied);
    EXPECT_EQ(img.at<std::uint8_t>(7 - 4, 7), kGreyOccupied);
    EXPECT_EQ(img.at<std::uint8_t>(7 - 6, 7), kGreyFree);
    EXPECT_EQ(img.at<std::uint8_t>(7 - 0, 0), kGreyFree);
    EXPECT_EQ(img.at<std::uint8_t>(0, 0), kGreyUnknown);  // cell (0, 7): top-left
    EXPECT_EQ(img.at<std::uint8_t>(7 - 1, 7), kGreyUnknown);
    EXPECT_EQ(cv::countNonZero(img == kGreyOccupied), rbpf::export_test::kOccupiedCells);
    EXPECT_EQ(cv::countNonZero(img == kGreyFree), rbpf::export_test::kFreeCells);
}

}  // namespace

TEST(MapImage, RasterIsTrinaryAndNorthUp) {
    const auto grid = smallGrid();
    ASSERT_EQ(grid.size_x, 10u);
    ASSERT_EQ(grid.size_y, 8u);
    const GreyImage img = rasterizeMap(grid);
    ASSERT_EQ(img.width, 10);
    ASSERT_EQ(img.height, 8);
    EXPECT_EQ(img.at(6, 2), kGreyOccupied);
    EXPECT_EQ(img.at(1, 7), kGreyFree);
    EXPECT_EQ(img.at(1, 2), kGreyUnknown);  // the mirror of (2,1): catches a missing flip
}

TEST(MapImage, ThresholdsAreConfigurableAndChecked) {
    const auto grid = smallGrid();
    // p_occ of cell (0,0) is 0.1: free by default, unknown when free_thresh is 0.05.
    MapImageParams p;
    p.free_thresh = 0.05;
    EXPECT_EQ(rasterizeMap(grid, p).at(7, 0), kGreyUnknown);
    p.free_thresh = 0.9;
    p.occupied_thresh = 0.5;
    EXPECT_THROW(rasterizeMap(grid, p), rbpf::ConfigError);
}

TEST(MapImage, PngReadsBack) {
    TempDir dir;
    const std::string p = dir.file("map.png");
    writeMapPng(smallGrid(), p);
    expectKnownCells(cv::imread(p, cv::IMREAD_UNCHANGED));
}

TEST(MapImage, PgmAndYamlInMapServerFormat) {
    TempDir dir;
    const std::string pgm = dir.file("map.pgm"), yaml_path = dir.file("map.yaml");
    writeMapPgmYaml(smallGrid(), pgm, yaml_path);
    expectKnownCells(cv::imread(pgm, cv::IMREAD_UNCHANGED));

    const auto y = mrpt::containers::yaml::FromFile(yaml_path);
    EXPECT_EQ(y["image"].as<std::string>(), "map.pgm");
    EXPECT_NEAR(y["resolution"].as<double>(), 0.1, 1e-6);
    ASSERT_TRUE(y["origin"].isSequence());
    ASSERT_EQ(y["origin"].asSequence().size(), 3u);
    EXPECT_NEAR(y["origin"](0).as<double>(), -0.5, 1e-6);  // lower-left corner
    EXPECT_NEAR(y["origin"](1).as<double>(), -0.2, 1e-6);
    EXPECT_NEAR(y["origin"](2).as<double>(), 0.0, 1e-12);
    EXPECT_EQ(y["negate"].as<int>(), 0);
    EXPECT_NEAR(y["occupied_thresh"].as<double>(), 0.65, 1e-9);
    EXPECT_NEAR(y["free_thresh"].as<double>(), 0.196, 1e-9);
    EXPECT_EQ(y["mode"].as<std::string>(), "trinary");
}

TEST(MapImage, UnwritablePathsAreIoErrors) {
    const auto grid = smallGrid();
    EXPECT_THROW(writeMapPng(grid, "/nonexistent-dir/map.png"), rbpf::IoError);
    TempDir dir;
    EXPECT_THROW(writeMapPgmYaml(grid, dir.file("map.pgm"), "/nonexistent-dir/map.yaml"),
                 rbpf::IoError);
}

TEST(MapImage, EveryCellValueGetsTheGreyOfItsProbability) {
    // One cell per value the cell type holds, in rows of 256: the image's grey must be the one
    // the cell's probability (MRPT's getCell) gives under the thresholds.
    using Cell = mrpt::maps::COccupancyGridMap2D::cellType;
    const int lowest = std::numeric_limits<Cell>::min(), highest = std::numeric_limits<Cell>::max();
    const int values = highest - lowest + 1, rows = (values + 255) / 256;
    mrpt::maps::COccupancyGridMap2D grid(0.0f, 25.6f, 0.0f, 0.1f * static_cast<float>(rows), 0.1f);
    ASSERT_EQ(grid.getSizeX(), 256u);
    ASSERT_EQ(static_cast<int>(grid.getSizeY()), rows);
    for (int v = lowest; v <= highest; ++v)
        grid.getRow((v - lowest) / 256)[(v - lowest) % 256] = static_cast<Cell>(v);
    MapImageParams params;
    params.occupied_thresh = 0.6;
    params.free_thresh = 0.3;
    const GreyImage image = rasterizeMap(rbpf::map::toGridCells(grid), params);
    int occupied = 0, free = 0, unknown = 0;
    for (int v = lowest; v <= highest; ++v) {
        const int cx = (v - lowest) % 256, cy = (v - lowest) / 256;
        const double p_occ = 1.0 - static_cast<double>(grid.getCell(cx, cy));
        const std::uint8_t expected = p_occ > 0.6   ? kGreyOccupied
                                      : p_occ < 0.3 ? kGreyFree
                                                    : kGreyUnknown;
        ASSERT_EQ(image.at(rows - 1 - cy, cx), expected) << "cell value " << v;
        (expected == kGreyOccupied ? occupied : expected == kGreyFree ? free : unknown) += 1;
    }
    EXPECT_GT(occupied, 0);
    EXPECT_GT(free, 0);
    EXPECT_GT(unknown, 0);
}
