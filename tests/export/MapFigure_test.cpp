// map-figure.png measures what it says: its scale bar and its metric grid, measured in the
// image against two walls a known distance apart, stand for the metres the layout names.
#include <rbpf/export/MapFigure.h>
#include <rbpf/mrpt/Grids.h>

#include <gtest/gtest.h>
#include <mrpt/maps/COccupancyGridMap2D.h>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "TempDir.h"

#include <cmath>
#include <vector>

namespace rbpf::exporter {
namespace {

bool is(const cv::Vec3b& p, const std::uint8_t (&bgr)[3]) {
    return p[0] == bgr[0] && p[1] == bgr[1] && p[2] == bgr[2];
}

TEST(MapFigure, ScaleBarAndGridMeasureWhatTheySay) {
    // 30 m x 20 m, all free, with two wall cells 10 m apart on a row off the grid lines.
    mrpt::maps::COccupancyGridMap2D grid(-15.0f, 15.0f, -10.0f, 10.0f, 0.05f);
    for (int cx = 0; cx < static_cast<int>(grid.getSizeX()); ++cx)
        for (int cy = 0; cy < static_cast<int>(grid.getSizeY()); ++cy) grid.setCell(cx, cy, 1.0f);
    const double wall_y = 3.3, wall_a = -5.1, wall_b = 4.9;
    grid.setCell(grid.x2idx(wall_a), grid.y2idx(wall_y), 0.0f);
    grid.setCell(grid.x2idx(wall_b), grid.y2idx(wall_y), 0.0f);
    MapFigureInput input;
    const rbpf::map::GridCells cells = rbpf::map::toGridCells(grid);
    input.grid = &cells;
    input.title = "test";
    for (int k = 0; k <= 20; ++k) input.trajectory.push_back({-10.0 + k, -6.0, 0.0});
    input.reference = {{-10.0, -7.0, 0.0}, {10.0, -7.0, 0.0}};

    test::TempDir dir;
    const std::string path = std::getenv("RBPF_FIGURE_OUT") ? std::getenv("RBPF_FIGURE_OUT")
                                                            : dir.file("map-figure.png");
    const MapFigureLayout layout = writeMapFigure(input, path);
    const cv::Mat img = cv::imread(path, cv::IMREAD_COLOR);
    ASSERT_FALSE(img.empty());
    ASSERT_EQ(img.cols, layout.width);
    ASSERT_EQ(img.rows, layout.height);

    // The map's frame: the black rectangle whose top edge is the first long black run.
    const auto black = [&](int r, int c) { return img.at<cv::Vec3b>(r, c) == cv::Vec3b(0, 0, 0); };
    int frame_top = -1, frame_left = -1, frame_right = -1, frame_bottom = -1;
    for (int r = 0; r < img.rows && frame_top < 0; ++r)
        for (int c = 0; c < img.cols; ++c) {
            int end = c;
            while (end < img.cols && black(r, end)) ++end;
            if (end - c >= 500) {
                frame_top = r;
                frame_left = c;
                frame_right = end - 1;
                break;
            }
            c = end;
        }
    ASSERT_GE(frame_top, 0) << "no frame";
    for (frame_bottom = frame_top;
         frame_bottom + 1 < img.rows && black(frame_bottom + 1, frame_left);)
        ++frame_bottom;

    // The two walls: inside the frame, the only black pixels on their row.
    std::vector<int> wall_columns;
    int wall_row = -1;
    for (int r = frame_top + 1; r < frame_bottom && wall_columns.empty(); ++r) {
        std::vector<int> columns;
        for (int c = frame_left + 1; c < frame_right; ++c)
            if (black(r, c)) columns.push_back(c);
        if (!columns.empty() && columns.back() - columns.front() > 100) {
            wall_columns = {columns.front(), columns.back()};
            wall_row = r;
        }
    }
    ASSERT_EQ(wall_columns.size(), 2u) << "walls not found";
    const double measured_ppm = (wall_columns[1] - wall_columns[0]) / (wall_b - wall_a);
    EXPECT_NEAR(measured_ppm, layout.pixels_per_metre, 0.01 * layout.pixels_per_metre);

    // The scale bar: every pixel of its colour, one solid bar.
    int left = img.cols, right = -1, top = img.rows, bottom = -1, count = 0;
    for (int r = 0; r < img.rows; ++r)
        for (int c = 0; c < img.cols; ++c)
            if (is(img.at<cv::Vec3b>(r, c), kFigureScaleBar)) {
                left = std::min(left, c);
                right = std::max(right, c);
                top = std::min(top, r);
                bottom = std::max(bottom, r);
                ++count;
            }
    ASSERT_GT(count, 0) << "no scale bar";
    EXPECT_EQ(count, (right - left + 1) * (bottom - top + 1)) << "not one solid bar";
    const double bar_m = (right - left + 1) / measured_ppm;
    EXPECT_NEAR(bar_m, layout.scale_bar_m, 2.0 / measured_ppm);
    EXPECT_EQ(niceLength(layout.scale_bar_m), layout.scale_bar_m);
    EXPECT_GE(bar_m, 30.0 / 10);  // a tenth to a quarter of the map's width
    EXPECT_LE(bar_m, 30.0 / 4 + 0.1);

    // The grid's vertical lines on the row of y = 1 m, between the walls and the trajectory.
    const int row = wall_row + static_cast<int>(std::lround((wall_y - 1.0) * measured_ppm));
    std::vector<int> lines;
    for (int c = 0; c < img.cols; ++c)
        if (is(img.at<cv::Vec3b>(row, c), kFigureGridLine)) lines.push_back(c);
    ASSERT_GE(lines.size(), 4u);
    for (std::size_t k = 1; k < lines.size(); ++k)
        EXPECT_NEAR((lines[k] - lines[k - 1]) / measured_ppm, layout.grid_m, 1.5 / measured_ppm)
            << "between grid lines " << k - 1 << " and " << k;
}

TEST(MapFigure, NiceLengthsAreOneTwoOrFiveTimesAPowerOfTen) {
    EXPECT_EQ(niceLength(7.3), 5.0);
    EXPECT_EQ(niceLength(2.0), 2.0);
    EXPECT_EQ(niceLength(19.9), 10.0);
    EXPECT_DOUBLE_EQ(niceLength(0.34), 0.2);
    EXPECT_EQ(niceLength(120.0), 100.0);
}

}  // namespace
}  // namespace rbpf::exporter
