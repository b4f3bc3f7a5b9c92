#include <rbpf/core/Errors.h>
#include <rbpf/export/ImageFile.h>
#include <rbpf/export/MapImage.h>
#include <rbpf/map/GridCells.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>

namespace rbpf::exporter {

namespace {

void writeImage(const GreyImage& image, const std::string& path, bool pgm) {
    const auto row_bytes = static_cast<std::size_t>(image.width);
    if (pgm)
        writePgm(path, image.width, image.height, image.pixels.data(), row_bytes);
    else
        writePng(path, image.width, image.height, 1, image.pixels.data(), row_bytes);
}

}  // namespace

CellGreys::CellGreys(const MapImageParams& params) {
    if (!(params.free_thresh >= 0.0 && params.free_thresh <= params.occupied_thresh &&
          params.occupied_thresh <= 1.0))
        throw ConfigError("map image thresholds: need 0 <= free_thresh <= occupied_thresh <= 1");
    using Cell = map::GridCells::Cell;
    constexpr int lowest = std::numeric_limits<Cell>::min();
    constexpr int highest = std::numeric_limits<Cell>::max();
    grey_.resize(static_cast<std::size_t>(highest - lowest + 1));
    for (int v = lowest; v <= highest; ++v) {
        // MRPT stores the probability of being free: p_occ = 1 - p_free.
        const double p_occ =
            1.0 - static_cast<double>(map::cellFreeProbability(static_cast<Cell>(v)));
        std::uint8_t grey = kGreyUnknown;
        if (p_occ > params.occupied_thresh)
            grey = kGreyOccupied;
        else if (p_occ < params.free_thresh)
            grey = kGreyFree;
        grey_[static_cast<std::size_t>(v - lowest)] = grey;
    }
}

std::uint8_t CellGreys::grey(std::int8_t value) const {
    constexpr int lowest = std::numeric_limits<map::GridCells::Cell>::min();
    return grey_[static_cast<std::size_t>(static_cast<int>(value) - lowest)];
}

void CellGreys::row(const map::GridCells& grid, int cy, std::uint8_t* out) const {
    const map::GridCells::Cell* cells = grid.row(static_cast<std::uint32_t>(cy));
    const int width = static_cast<int>(grid.size_x);
    // The table read through a local pointer: a store to `out` (bytes) could otherwise be taken
    // to change grey_'s own pointer, which would then be read again for every cell.
    constexpr int lowest = std::numeric_limits<map::GridCells::Cell>::min();
    const std::uint8_t* const lut = grey_.data() - lowest;
    for (int cx = 0; cx < width; ++cx) out[cx] = lut[static_cast<int>(cells[cx])];
}

GreyImage rasterizeMap(const map::GridCells& grid, const MapImageParams& params) {
    const CellGreys greys(params);
    GreyImage image;
    image.width = static_cast<int>(grid.size_x);
    image.height = static_cast<int>(grid.size_y);
    image.pixels.resize(static_cast<std::size_t>(image.width) *
                        static_cast<std::size_t>(image.height));
    // North up: cell row cy (y increasing) lands on image row height-1-cy.
    for (int cy = 0; cy < image.height; ++cy)
        greys.row(grid, cy,
                  image.pixels.data() + static_cast<std::size_t>(image.height - 1 - cy) *
                                            static_cast<std::size_t>(image.width));
    return image;
}

void writeMapPng(const map::GridCells& grid, const std::string& path,
                 const MapImageParams& params) {
    writeMapPng(rasterizeMap(grid, params), path);
}

void writeMapPng(const GreyImage& image, const std::string& path) {
    writeImage(image, path, false);
}

void writeMapPgmYaml(const map::GridCells& grid, const std::string& pgm_path,
                     const std::string& yaml_path, const MapImageParams& params) {
    writeMapPgmYaml(rasterizeMap(grid, params), grid, pgm_path, yaml_path, params);
}

void writeMapPgmYaml(const GreyImage& image, const map::GridCells& grid,
                     const std::string& pgm_path, const std::string& yaml_path,
                     const MapImageParams& params) {
    if (image.width != static_cast<int>(grid.size_x) ||
        image.height != static_cast<int>(grid.size_y))
        throw ConfigError("writeMapPgmYaml: the image is not the grid's");
    writeImage(image, pgm_path, true);

    namespace fs = std::filesystem;
    const fs::path pgm(pgm_path), yaml(yaml_path);
    std::error_code ec;
    const bool same_dir =
        fs::equivalent(fs::absolute(pgm).parent_path(), fs::absolute(yaml).parent_path(), ec);
    const std::string image_entry = same_dir && !ec ? pgm.filename().string() : pgm_path;

    std::ofstream out(yaml_path);
    if (!out) throw IoError::at(yaml_path, 0, "cannot write file");
    char buf[256];
    std::snprintf(buf, sizeof buf,
                  "resolution: %.6f\norigin: [%.6f, %.6f, 0.0]\nnegate: 0\n"
                  "occupied_thresh: %.6g\nfree_thresh: %.6g\nmode: trinary\n",
                  static_cast<double>(grid.resolution), static_cast<double>(grid.x_min),
                  static_cast<double>(grid.y_min), params.occupied_thresh, params.free_thresh);
    out << "image: " << image_entry << "\n" << buf;
    out.flush();
    if (!out) throw IoError::at(yaml_path, 0, "write failed");
}

}  // namespace rbpf::exporter
