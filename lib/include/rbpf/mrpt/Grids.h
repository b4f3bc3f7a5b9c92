#pragma once

// Our dense grid and MRPT's COccupancyGridMap2D, both ways (the same geometry and cells).

#include <rbpf/map/GridCells.h>

#include <memory>

namespace mrpt::maps {
class COccupancyGridMap2D;
}

namespace rbpf::map {

GridCells toGridCells(const mrpt::maps::COccupancyGridMap2D& grid);
/// An MRPT grid with `cells`' geometry and cells (its options MRPT's defaults).
std::shared_ptr<mrpt::maps::COccupancyGridMap2D> toMrptGrid(const GridCells& cells);

}  // namespace rbpf::map
