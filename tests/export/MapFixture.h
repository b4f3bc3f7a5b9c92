#pragma once

#include <rbpf/map/GridCells.h>
#include <rbpf/mrpt/Grids.h>

#include <mrpt/maps/COccupancyGridMap2D.h>

namespace rbpf::export_test {

/// A 10 x 8 grid at 0.1 m, x in [-0.5, 0.5], y in [-0.2, 0.6], all unknown except
/// occupied cells (2,1) and the 3 x 2 block (5..7, 3..4), and free cells (7,6) and (0,0); set
/// through MRPT's own grid.
inline map::GridCells smallGrid() {
    mrpt::maps::COccupancyGridMap2D grid(-0.5f, 0.5f, -0.2f, 0.6f, 0.1f);
    grid.setCell(2, 1, 0.0f);  // MRPT stores p(free): 0 is occupied
    for (int cx = 5; cx <= 7; ++cx)
        for (int cy = 3; cy <= 4; ++cy) grid.setCell(cx, cy, 0.05f);
    grid.setCell(7, 6, 1.0f);
    grid.setCell(0, 0, 0.9f);
    return map::toGridCells(grid);
}
constexpr int kOccupiedCells = 7;
constexpr int kFreeCells = 2;

}  // namespace rbpf::export_test
