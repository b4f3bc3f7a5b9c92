#include <rbpf/core/Errors.h>
#include <rbpf/export/MapImage.h>

#include <mrpt/maps/COccupancyGridMap2D.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

namespace rbpf::exporter {

namespace {

void writeImage(const GreyImage& image, const std::string& path) {
    // OpenCV only wraps the buffer here; imwrite picks PNG or binary PGM from the extension.
    const cv::Mat mat(image.height, image.width, CV_8UC1,
                      const_cast<std::uint8_t*>(image.pixels.data()));
    bool ok = false;
    try {
        ok = !image.pixels.empty() && cv::imwrite(path, mat);
    } catch (const cv::Exception& e) {
        throw IoError::at(path, 0, std::string("cannot write image: ") + e.what());
    }
    if (!ok) throw IoError::at(path, 0, "cannot write image");
}

}  // namespace

CellGreys::CellGreys(const MapImageParams& params) {
    if (!(params.free_thresh >= 0.0 && params.free_thresh <= params.occupied_thresh &&
          params.occupied_thresh <= 1.0))
        throw ConfigError("map image thresholds: need 0 <= free_thresh <= occupied_thresh <= 1");
    using Cell = mrpt::maps::COccupancyGridMap2D::cellType;
    constexpr int lowest = std::numeric_limits<Cell>::min();
    constexpr int highest = std::numeric_limits<Cell>::max();
    grey_.resize(static_cast<std::size_t>(highest - lowest + 1));
    for (int v = lowest; v <= highest; ++v) {
        // MRPT stores the probability of being free: p_occ = 1 - getCell().
        const double p_occ =
            1.0 - static_cast<double>(mrpt::maps::COccupancyGridMap2D::l2p(static_cast<Cell>(v)));
        std::uint8_t grey = kGreyUnknown;
        if (p_occ > params.occupied_thresh)
            grey = kGreyOccupied;
        else if (p_occ < params.free_thresh)
            grey = kGreyFree;
        grey_[static_cast<std::size_t>(v - lowest)] = grey;
    }
}

void CellGreys::row(const mrpt::maps::COccupancyGridMap2D& grid, int cy, std::uint8_t* out) const {
    using Cell = mrpt::maps::COccupancyGridMap2D::cellType;
    constexpr int lowest = std::numeric_limits<Cell>::min();
    const Cell* cells = grid.getRow(cy);
    const int width = static_cast<int>(grid.getSizeX());
    for (int cx = 0; cx < width; ++cx)
        out[cx] = grey_[static_cast<std::size_t>(static_cast<int>(cells[cx]) - lowest)];
}

GreyImage rasterizeMap(const mrpt::maps::COccupancyGridMap2D& grid, const MapImageParams& params) {
    const CellGreys greys(params);
    GreyImage image;
    image.width = static_cast<int>(grid.getSizeX());
    image.height = static_cast<int>(grid.getSizeY());
    image.pixels.resize(static_cast<std::size_t>(image.width) *
                        static_cast<std::size_t>(image.height));
    // North up: cell row cy (y increasing) lands on image row height-1-cy.
    for (int cy = 0; cy < image.height; ++cy)
        greys.row(grid, cy,
                  image.pixels.data() + static_cast<std::size_t>(image.height - 1 - cy) *
                                            static_cast<std::size_t>(image.width));
    return image;
}

void writeMapPng(const mrpt::maps::COccupancyGridMap2D& grid, const std::string& path,
                 const MapImageParams& params) {
    writeImage(rasterizeMap(grid, params), path);
}

void writeMapPgmYaml(const mrpt::maps::COccupancyGridMap2D& grid, const std::string& pgm_path,
                     const std::string& yaml_path, const MapImageParams& params) {
    writeImage(rasterizeMap(grid, params), pgm_path);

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
                  static_cast<double>(grid.getResolution()), static_cast<double>(grid.getXMin()),
                  static_cast<double>(grid.getYMin()), params.occupied_thresh, params.free_thresh);
    out << "image: " << image_entry << "\n" << buf;
    out.flush();
    if (!out) throw IoError::at(yaml_path, 0, "write failed");
}

}  // namespace rbpf::exporter
