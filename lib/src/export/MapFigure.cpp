#include <rbpf/core/Errors.h>
#include <rbpf/export/ImageFile.h>
#include <rbpf/export/MapFigure.h>
#include <rbpf/export/MapImage.h>
#include <rbpf/map/GridCells.h>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace rbpf::exporter {

namespace {

constexpr int kMarginLeft = 70, kMarginTop = 50, kMarginRight = 30, kMarginBottom = 120;
constexpr int kMinWidth = 820;        // room for the legend
constexpr int kTargetSide = 1400;     // the map's longer side, in pixels, when it is small
constexpr int kMaxSide = 2800;        // ... and at most, for a large map
constexpr int kCropMarginCells = 20;  // around what was seen
constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;

const cv::Scalar kBlack(0, 0, 0), kWhite(255, 255, 255);
const cv::Scalar kTrajectory(200, 90, 20), kReference(0, 150, 0);
const cv::Scalar kStart(0, 170, 0), kEnd(0, 0, 220);

cv::Scalar colour(const std::uint8_t (&bgr)[3]) { return cv::Scalar(bgr[0], bgr[1], bgr[2]); }

std::string metres(double m) {
    char text[32];
    std::snprintf(text, sizeof text, "%g m", m);
    return text;
}

void text(cv::Mat& img, const std::string& s, cv::Point at, double scale = 0.45) {
    // No anti-aliasing: the figure's other colours stay exactly as drawn.
    cv::putText(img, s, at, kFont, scale, kBlack, 1, cv::LINE_8);
}

}  // namespace

double niceLength(double m) {
    if (!(m > 0.0) || !std::isfinite(m)) return 1.0;
    const double decade = std::pow(10.0, std::floor(std::log10(m)));
    for (const double f : {5.0, 2.0, 1.0})
        if (f * decade <= m) return f * decade;
    return decade;
}

MapFigureLayout renderMapFigure(const MapFigureInput& input, std::vector<std::uint8_t>& bgr) {
    if (!input.grid) throw ConfigError("map figure: no map");
    const auto& grid = *input.grid;
    GreyImage own;
    if (!input.grey) own = rasterizeMap(grid);
    const GreyImage& grey = input.grey ? *input.grey : own;
    if (grey.width != static_cast<int>(grid.size_x) || grey.height != static_cast<int>(grid.size_y))
        throw ConfigError("map figure: the grey image is not the grid's");
    const double res = grid.resolution;
    const auto column = [&](double x) {
        return static_cast<int>(std::floor((x - grid.x_min) / res));
    };
    const auto row = [&](double y) {
        return grey.height - 1 - static_cast<int>(std::floor((y - grid.y_min) / res));
    };

    // What was seen: the known cells and the paths, with a margin.
    int c0 = grey.width, c1 = -1, r0 = grey.height, r1 = -1;
    const auto include = [&](int r, int c) {
        c0 = std::min(c0, c);
        c1 = std::max(c1, c);
        r0 = std::min(r0, r);
        r1 = std::max(r1, r);
    };
    for (int r = 0; r < grey.height; ++r)
        for (int c = 0; c < grey.width; ++c)
            if (grey.at(r, c) != kGreyUnknown) include(r, c);
    for (const auto* path : {&input.trajectory, &input.reference})
        for (const Pose2& p : *path) include(row(p.y), column(p.x));
    if (c1 < 0) {  // nothing seen: the whole grid
        c0 = r0 = 0;
        c1 = grey.width - 1;
        r1 = grey.height - 1;
    }
    c0 = std::max(0, c0 - kCropMarginCells);
    r0 = std::max(0, r0 - kCropMarginCells);
    c1 = std::min(grey.width - 1, c1 + kCropMarginCells);
    r1 = std::min(grey.height - 1, r1 + kCropMarginCells);
    const cv::Mat whole(grey.height, grey.width, CV_8UC1,
                        const_cast<std::uint8_t*>(grey.pixels.data()));
    const cv::Mat crop = whole(cv::Range(r0, r1 + 1), cv::Range(c0, c1 + 1));

    // Whole pixels per cell for a small map, whole cells per pixel for a large one.
    const int side = std::max(crop.cols, crop.rows);
    double pixels_per_cell = 1.0;
    if (side <= kTargetSide)
        pixels_per_cell = std::max(1, kTargetSide / side);
    else if (side > kMaxSide)
        pixels_per_cell = 1.0 / std::ceil(static_cast<double>(side) / kMaxSide);
    cv::Mat scaled;
    cv::resize(crop, scaled,
               cv::Size(static_cast<int>(std::lround(crop.cols * pixels_per_cell)),
                        static_cast<int>(std::lround(crop.rows * pixels_per_cell))),
               0, 0, pixels_per_cell >= 1.0 ? cv::INTER_NEAREST : cv::INTER_AREA);

    MapFigureLayout layout;
    layout.pixels_per_metre = pixels_per_cell / res;
    layout.width = std::max(kMinWidth, scaled.cols + kMarginLeft + kMarginRight);
    layout.height = scaled.rows + kMarginTop + kMarginBottom;
    // Drawn in the caller's buffer: one figure-sized picture in memory, not a second for a copy.
    bgr.assign(static_cast<std::size_t>(layout.height) * static_cast<std::size_t>(layout.width) * 3,
               255);
    cv::Mat img(layout.height, layout.width, CV_8UC3, bgr.data());
    cv::Mat map_area = img(cv::Rect(kMarginLeft, kMarginTop, scaled.cols, scaled.rows));
    cv::cvtColor(scaled, map_area, cv::COLOR_GRAY2BGR);

    // World metres to figure pixels: the crop's top-left corner is (x_left, y_top).
    const double x_left = grid.x_min + c0 * res;
    const double y_top = grid.y_min + (grey.height - r0) * res;
    const auto to_px = [&](double x, double y) {
        return cv::Point2d(kMarginLeft + (x - x_left) * layout.pixels_per_metre,
                           kMarginTop + (y_top - y) * layout.pixels_per_metre);
    };
    const double width_m = scaled.cols / layout.pixels_per_metre;
    const double height_m = scaled.rows / layout.pixels_per_metre;

    // The metric grid, every grid_m metres, labelled along the left and bottom edges.
    layout.grid_m = niceLength(std::max(width_m, height_m) / 5.0);
    const double g = layout.grid_m;
    for (double x = std::ceil(x_left / g) * g; x <= x_left + width_m; x += g) {
        const int px = static_cast<int>(std::lround(to_px(x, 0).x));
        cv::line(img, {px, kMarginTop}, {px, kMarginTop + scaled.rows - 1}, colour(kFigureGridLine),
                 1, cv::LINE_8);
        text(img, metres(std::abs(x) < 1e-9 ? 0.0 : x), {px - 12, kMarginTop + scaled.rows + 16},
             0.4);
    }
    for (double y = std::ceil((y_top - height_m) / g) * g; y <= y_top; y += g) {
        const int py = static_cast<int>(std::lround(to_px(0, y).y));
        cv::line(img, {kMarginLeft, py}, {kMarginLeft + scaled.cols - 1, py},
                 colour(kFigureGridLine), 1, cv::LINE_8);
        text(img, metres(std::abs(y) < 1e-9 ? 0.0 : y), {4, py + 4}, 0.4);
    }
    cv::rectangle(img, cv::Rect(kMarginLeft - 1, kMarginTop - 1, scaled.cols + 2, scaled.rows + 2),
                  kBlack, 1, cv::LINE_8);

    // The paths, the reference under the estimate; start and end of the estimate.
    const auto polyline = [&](const std::vector<Pose2>& path, const cv::Scalar& c) {
        std::vector<cv::Point> points;
        points.reserve(path.size());
        for (const Pose2& p : path) points.emplace_back(to_px(p.x, p.y));
        if (points.size() >= 2) cv::polylines(img, points, false, c, 2, cv::LINE_AA);
    };
    polyline(input.reference, kReference);
    polyline(input.trajectory, kTrajectory);
    if (!input.trajectory.empty()) {
        const cv::Point start = to_px(input.trajectory.front().x, input.trajectory.front().y);
        const cv::Point end = to_px(input.trajectory.back().x, input.trajectory.back().y);
        cv::circle(img, start, 7, kStart, cv::FILLED, cv::LINE_AA);
        cv::circle(img, start, 7, kBlack, 1, cv::LINE_AA);
        cv::rectangle(img, cv::Rect(end.x - 6, end.y - 6, 13, 13), kEnd, cv::FILLED);
        cv::rectangle(img, cv::Rect(end.x - 6, end.y - 6, 13, 13), kBlack, 1);
    }

    // Title; scale bar; legend.
    char title[256];
    std::snprintf(title, sizeof title, "%s   (%g m per cell, %.0f x %.0f m shown)",
                  input.title.c_str(), res, width_m, height_m);
    text(img, title, {kMarginLeft, 30}, 0.55);
    const int bar_y = kMarginTop + scaled.rows + 36;
    layout.scale_bar_m = niceLength(width_m / 4.0);
    layout.scale_bar_px =
        static_cast<int>(std::lround(layout.scale_bar_m * layout.pixels_per_metre));
    cv::rectangle(img, cv::Rect(kMarginLeft, bar_y, layout.scale_bar_px, 8),
                  colour(kFigureScaleBar), cv::FILLED, cv::LINE_8);
    text(img, metres(layout.scale_bar_m), {kMarginLeft + layout.scale_bar_px + 10, bar_y + 9});

    int x = kMarginLeft;
    const int legend_y = bar_y + 44;
    const auto legend_line = [&](const cv::Scalar& c, const std::string& label) {
        cv::line(img, {x, legend_y - 4}, {x + 28, legend_y - 4}, c, 2, cv::LINE_AA);
        text(img, label, {x + 34, legend_y});
        x += 44 + static_cast<int>(label.size()) * 8;
    };
    legend_line(kTrajectory, "trajectory (best particle)");
    if (!input.reference.empty())
        legend_line(kReference,
                    input.reference_label.empty() ? "reference" : input.reference_label);
    cv::circle(img, {x + 6, legend_y - 4}, 6, kStart, cv::FILLED, cv::LINE_AA);
    text(img, "start", {x + 18, legend_y});
    x += 70;
    cv::rectangle(img, cv::Rect(x, legend_y - 10, 12, 12), kEnd, cv::FILLED);
    text(img, "end", {x + 18, legend_y});
    x += 60;
    for (const auto& [grey_level, label] : {std::pair<int, const char*>{kGreyOccupied, "occupied"},
                                            {kGreyFree, "free"},
                                            {kGreyUnknown, "unknown"}}) {
        cv::rectangle(img, cv::Rect(x, legend_y - 10, 12, 12),
                      cv::Scalar(grey_level, grey_level, grey_level), cv::FILLED);
        cv::rectangle(img, cv::Rect(x, legend_y - 10, 12, 12), kBlack, 1);
        text(img, label, {x + 18, legend_y});
        x += 30 + static_cast<int>(std::char_traits<char>::length(label)) * 8;
    }

    return layout;
}

MapFigureLayout writeMapFigure(const MapFigureInput& input, const std::string& path) {
    std::vector<std::uint8_t> bgr;
    const MapFigureLayout layout = renderMapFigure(input, bgr);
    writePng(path, layout.width, layout.height, 3, bgr.data(),
             static_cast<std::size_t>(layout.width) * 3);
    return layout;
}

}  // namespace rbpf::exporter
