#pragma once
// map-figure.png: the map as it goes into a report. The explored part of the grid (trinary
// greys, map_server's thresholds), a metric grid with its coordinates, the trajectory with its
// start and end marked, the reference when one is given (already in the map's frame), a scale
// bar and a legend, on a white canvas.
#include <rbpf/core/Pose2.h>

#include <cstdint>
#include <string>
#include <vector>

namespace rbpf::map {
struct GridCells;
}

namespace rbpf::exporter {

struct GreyImage;

struct MapFigureInput {
    const map::GridCells* grid = nullptr;
    /// The grid's rasterizeMap at the default thresholds when the caller has it (it is then not
    /// rasterized again); null: the figure rasterizes the grid itself.
    const GreyImage* grey = nullptr;
    std::vector<Pose2> trajectory;  ///< the best particle's path
    std::vector<Pose2> reference;   ///< in the map's frame; empty: none
    std::string title;              ///< the first line above the map (the log's name)
    std::string reference_label;    ///< the legend's text for the reference ("reference, ATE ...")
};

/// What was drawn, in figure pixels and metres (for the tests and the caller's messages).
struct MapFigureLayout {
    int width = 0, height = 0;    ///< the figure
    double pixels_per_metre = 0;  ///< map scale in the figure
    double scale_bar_m = 0;       ///< the length the scale bar stands for (its label)
    int scale_bar_px = 0;         ///< its length drawn
    double grid_m = 0;            ///< spacing of the metric grid
};

/// Colours (B, G, R) no other element of the figure uses, so a reader can find them.
constexpr std::uint8_t kFigureScaleBar[3] = {40, 40, 40};
constexpr std::uint8_t kFigureGridLine[3] = {230, 190, 160};

/// Draws the figure. Throws ConfigError without a grid.
MapFigureLayout renderMapFigure(const MapFigureInput& input, std::vector<std::uint8_t>& bgr);
/// Draws and writes it as PNG. Throws IoError naming `path` when it cannot be written.
MapFigureLayout writeMapFigure(const MapFigureInput& input, const std::string& path);

/// The "nice" length (1, 2 or 5 times a power of ten) closest below `metres`.
double niceLength(double metres);

}  // namespace rbpf::exporter
