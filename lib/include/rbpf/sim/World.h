#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace mrpt::maps {
class COccupancyGridMap2D;
}

namespace rbpf::sim {

/// A simulated world: a binary occupancy raster. Cell (cx, cy) covers
/// [origin_x + cx*res, origin_x + (cx+1)*res) x [origin_y + cy*res, ...); row cy = 0 is the
/// smallest y. Everything outside the raster counts as occupied (rays stop at the border).
struct World {
    double resolution = 0.05;  ///< m per cell
    double origin_x = 0.0;     ///< world x of the lower-left corner of cell (0, 0), m
    double origin_y = 0.0;
    int width = 0;                       ///< cells along x
    int height = 0;                      ///< cells along y
    std::vector<std::uint8_t> occupied;  ///< width*height, row-major from cy = 0; 1 = wall

    World() = default;
    World(int w, int h, double res, double ox = 0.0, double oy = 0.0);

    bool inside(int cx, int cy) const { return cx >= 0 && cy >= 0 && cx < width && cy < height; }
    bool isOccupied(int cx, int cy) const {
        return !inside(cx, cy) || occupied[index(cx, cy)] != 0;
    }
    void set(int cx, int cy, bool occ) {
        if (inside(cx, cy)) occupied[index(cx, cy)] = occ ? 1 : 0;
    }
    std::size_t index(int cx, int cy) const {
        return static_cast<std::size_t>(cy) * static_cast<std::size_t>(width) +
               static_cast<std::size_t>(cx);
    }
    /// Cell containing world point (x, y) (may be outside the raster).
    int cellX(double x) const;
    int cellY(double y) const;
    bool isOccupiedAt(double x, double y) const { return isOccupied(cellX(x), cellY(y)); }
    /// World coordinates of a cell centre.
    double centreX(int cx) const { return origin_x + (cx + 0.5) * resolution; }
    double centreY(int cy) const { return origin_y + (cy + 0.5) * resolution; }
    double sizeX() const { return width * resolution; }
    double sizeY() const { return height * resolution; }

    /// Marks the axis-aligned box [x0, x1] x [y0, y1] (metres) occupied or free: every cell whose
    /// centre lies inside.
    void fillBox(double x0, double y0, double x1, double y1, bool occ);
};

/// True when a disc of radius `r` (m) centred at (x, y) overlaps a wall cell, or reaches outside
/// the raster: the collision test of a round robot.
bool discHitsWall(const World& world, double x, double y, double r);

/// Reads a floor plan image (PNG, PGM, anything OpenCV reads): dark pixels (grey < 128) are
/// walls, one pixel per `resolution` metres, the image's top row is the largest y, its
/// lower-left corner at (origin_x, origin_y). Throws IoError naming the file when unreadable,
/// ConfigError when resolution <= 0.
World loadWorldImage(const std::string& path, double resolution, double origin_x = 0.0,
                     double origin_y = 0.0);

/// Reads a ROS map_server YAML (image, resolution, origin, negate, occupied_thresh) and its
/// image: cells darker than occupied_thresh are walls (unknown counts as free).
/// Throws IoError naming the file for bad content.
World loadWorldMapYaml(const std::string& yaml_path);

/// Reads a serialized mrpt::maps::COccupancyGridMap2D (.gridmap, plain or gzip): cells with
/// occupancy probability > 0.5 are walls; unknown cells count as free. IoError naming the file.
World loadWorldGridmap(const std::string& path);

/// The world as an MRPT grid of the same geometry: walls p_occ = 1, the rest p_occ = 0.
std::unique_ptr<mrpt::maps::COccupancyGridMap2D> toOccupancyGrid(const World& world);

/// Distance (m) from each cell centre to the nearest wall cell centre (exact Euclidean distance
/// transform); the raster border counts as a wall just outside. Same layout as World::occupied.
std::vector<float> clearanceMap(const World& world);

}  // namespace rbpf::sim
