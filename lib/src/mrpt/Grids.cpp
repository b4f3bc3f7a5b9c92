#include <rbpf/core/Errors.h>
#include <rbpf/mrpt/Grids.h>

#include <mrpt/maps/COccupancyGridMap2D.h>

#include <algorithm>
#include <type_traits>

namespace rbpf::map {

static_assert(std::is_same_v<GridCells::Cell, mrpt::maps::COccupancyGridMap2D::cellType>,
              "MRPT's grid cells are not the 8-bit cells GridCells holds");

GridCells toGridCells(const mrpt::maps::COccupancyGridMap2D& grid) {
    GridCells out;
    out.size_x = static_cast<std::uint32_t>(grid.getSizeX());
    out.size_y = static_cast<std::uint32_t>(grid.getSizeY());
    out.x_min = grid.getXMin();
    out.x_max = grid.getXMax();
    out.y_min = grid.getYMin();
    out.y_max = grid.getYMax();
    out.resolution = grid.getResolution();
    const auto& raw = grid.getRawMap();
    out.cells.assign(raw.begin(), raw.end());
    return out;
}

std::shared_ptr<mrpt::maps::COccupancyGridMap2D> toMrptGrid(const GridCells& cells) {
    auto out = std::make_shared<mrpt::maps::COccupancyGridMap2D>();
    if (cells.size_x == 0 || cells.size_y == 0) return out;
    out->setSize(cells.x_min, cells.x_max, cells.y_min, cells.y_max, cells.resolution, 0.5f);
    if (out->getSizeX() != cells.size_x || out->getSizeY() != cells.size_y)
        throw RuntimeError("a grid of " + std::to_string(cells.size_x) + " x " +
                           std::to_string(cells.size_y) + " cells has bounds MRPT sizes " +
                           std::to_string(out->getSizeX()) + " x " +
                           std::to_string(out->getSizeY()));
    for (std::uint32_t y = 0; y < cells.size_y; ++y)
        std::copy(cells.row(y), cells.row(y) + cells.size_x, out->getRow(static_cast<int>(y)));
    return out;
}

}  // namespace rbpf::map
