#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace rbpf::map {

/// A dense occupancy grid holding what MRPT 2.5's COccupancyGridMap2D holds, without MRPT:
/// its geometry (the bounds MRPT rounds to its resolution, the cell counts) and its 8-bit cells
/// (Debian builds MRPT with OCCUPANCY_GRIDMAP_CELL_SIZE_8BITS), each the log-odds of the cell
/// being *free* in MRPT's integer scale (16 per unit of natural log-odds, -127 .. 127). What the
/// map exports (images, map.bt, map.gridmap) and the viewers read.
struct GridCells {
    using Cell = std::int8_t;

    std::uint32_t size_x = 0, size_y = 0;                          ///< cells
    float x_min = 0.0f, x_max = 0.0f, y_min = 0.0f, y_max = 0.0f;  ///< metres
    float resolution = 0.0f;                                       ///< metres per cell
    std::vector<Cell> cells;  ///< row-major, y increasing: cells[x + y * size_x]

    const Cell* row(std::uint32_t y) const { return &cells[std::size_t{y} * size_x]; }
    Cell* row(std::uint32_t y) { return &cells[std::size_t{y} * size_x]; }
    Cell at(std::uint32_t x, std::uint32_t y) const { return row(y)[x]; }
    /// x (y) of the centre of column cx (row cy), as MRPT computes it.
    float idx2x(std::uint32_t cx) const {
        return x_min + (static_cast<float>(cx) + 0.5f) * resolution;
    }
    float idx2y(std::uint32_t cy) const {
        return y_min + (static_cast<float>(cy) + 0.5f) * resolution;
    }
    /// The column (row) holding x (y), as MRPT computes it (truncated: not for x < x_min).
    int x2idx(double x) const { return static_cast<int>((x - x_min) / resolution); }
    int y2idx(double y) const { return static_cast<int>((y - y_min) / resolution); }
};

/// MRPT's lowest and highest cell values (its int8 log-odds traits; -128 is read as -127).
constexpr int kCellMin = -127, kCellMax = 127;

/// The probability of being free of a cell value: MRPT's l2p, the same float for every value.
float cellFreeProbability(GridCells::Cell value);
/// The cell value of a probability of being free in [0, 1]: MRPT's p2l, the same for every p.
GridCells::Cell freeProbabilityCell(float p_free);

/// A grid of the box [x_min, x_max) x [y_min, y_max) at `resolution`, every cell p = 0.5, with
/// the bounds and sizes MRPT's COccupancyGridMap2D::setSize gives for the same arguments.
GridCells unknownGrid(float x_min, float x_max, float y_min, float y_max, float resolution);

}  // namespace rbpf::map
