#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace rbpf::map {
struct GridCells;
}

namespace rbpf::exporter {

/// Trinary classification of a cell by its occupancy probability p_occ = 1 - p_free
/// (map::cellFreeProbability: MRPT's cells hold the probability of being free): occupied when p_occ
/// > occupied_thresh, free when p_occ < free_thresh, unknown otherwise. Defaults are map_server's.
struct MapImageParams {
    double occupied_thresh = 0.65;
    double free_thresh = 0.196;
};

/// Grey levels of map_server's trinary convention (map_saver writes the same).
constexpr std::uint8_t kGreyOccupied = 0;
constexpr std::uint8_t kGreyFree = 254;
constexpr std::uint8_t kGreyUnknown = 205;

/// An 8-bit image of the grid, row-major, north up: row 0 is the cells of largest y, column 0
/// the cells of smallest x; one pixel per cell.
struct GreyImage {
    int width = 0;
    int height = 0;
    std::vector<std::uint8_t> pixels;
    std::uint8_t at(int row, int col) const {
        return pixels[static_cast<std::size_t>(row) * static_cast<std::size_t>(width) +
                      static_cast<std::size_t>(col)];
    }
};

/// The grey level of every value a cell of the grid can hold, computed once: MRPT's
/// conversion of the value to a probability (map::cellFreeProbability), then the thresholds. Throws
/// ConfigError when the thresholds are not 0 <= free_thresh <= occupied_thresh <= 1.
class CellGreys {
   public:
    explicit CellGreys(const MapImageParams& params = {});
    /// The grey level of one cell value.
    std::uint8_t grey(std::int8_t value) const;
    /// The grey levels of the cells of row cy (y increasing) of `grid`, into out[0 .. size x).
    void row(const map::GridCells& grid, int cy, std::uint8_t* out) const;

   private:
    std::vector<std::uint8_t> grey_;  ///< by the cell's value minus the cell type's lowest
};

/// The grid as trinary grey levels (CellGreys'). Throws ConfigError when the thresholds are not
/// 0 <= free_thresh <= occupied_thresh <= 1.
GreyImage rasterizeMap(const map::GridCells& grid, const MapImageParams& params = {});

/// Writes the grid as an 8-bit grey PNG. Throws IoError naming `path` when it cannot be written.
void writeMapPng(const map::GridCells& grid, const std::string& path,
                 const MapImageParams& params = {});
/// Writes `image` (a grid's rasterizeMap) as an 8-bit grey PNG, for a caller that writes the
/// same image into several files and rasterizes it once.
void writeMapPng(const GreyImage& image, const std::string& path);

/// Writes a ROS map_server pair: a binary PGM and its YAML (image, resolution, origin [x, y, 0.0]
/// of the lower-left corner, negate 0, the thresholds, mode trinary). The YAML's image entry is
/// the PGM's file name when both are in the same folder, otherwise the PGM path as given.
/// Throws IoError naming the file that cannot be written.
void writeMapPgmYaml(const map::GridCells& grid, const std::string& pgm_path,
                     const std::string& yaml_path, const MapImageParams& params = {});
/// The same pair from `image`, the rasterizeMap of `grid` at `params` (the YAML's origin,
/// resolution and thresholds come from them). Throws ConfigError when the image is not the
/// grid's size.
void writeMapPgmYaml(const GreyImage& image, const map::GridCells& grid,
                     const std::string& pgm_path, const std::string& yaml_path,
                     const MapImageParams& params = {});

}  // namespace rbpf::exporter
