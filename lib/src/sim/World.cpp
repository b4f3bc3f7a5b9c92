#include <rbpf/sim/World.h>

#include <rbpf/core/Errors.h>
#include <rbpf/core/YamlFile.h>

#include <mrpt/containers/yaml.h>
#include <mrpt/io/CFileGZInputStream.h>
#include <mrpt/maps/COccupancyGridMap2D.h>
#include <mrpt/serialization/CArchive.h>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>

namespace rbpf::sim {

World::World(int w, int h, double res, double ox, double oy)
    : resolution(res),
      origin_x(ox),
      origin_y(oy),
      width(w),
      height(h),
      occupied(static_cast<std::size_t>(w) * static_cast<std::size_t>(h), 0) {}

int World::cellX(double x) const {
    return static_cast<int>(std::floor((x - origin_x) / resolution));
}
int World::cellY(double y) const {
    return static_cast<int>(std::floor((y - origin_y) / resolution));
}

void World::fillBox(double x0, double y0, double x1, double y1, bool occ) {
    // Cells whose centre lies inside the box: centre = origin + (c + 0.5) res.
    const int cx0 = static_cast<int>(std::ceil((x0 - origin_x) / resolution - 0.5));
    const int cx1 = static_cast<int>(std::floor((x1 - origin_x) / resolution - 0.5));
    const int cy0 = static_cast<int>(std::ceil((y0 - origin_y) / resolution - 0.5));
    const int cy1 = static_cast<int>(std::floor((y1 - origin_y) / resolution - 0.5));
    for (int cy = std::max(cy0, 0); cy <= std::min(cy1, height - 1); ++cy)
        for (int cx = std::max(cx0, 0); cx <= std::min(cx1, width - 1); ++cx) set(cx, cy, occ);
}

bool discHitsWall(const World& w, double x, double y, double r) {
    const int cx0 = w.cellX(x - r), cx1 = w.cellX(x + r);
    const int cy0 = w.cellY(y - r), cy1 = w.cellY(y + r);
    for (int cy = cy0; cy <= cy1; ++cy) {
        for (int cx = cx0; cx <= cx1; ++cx) {
            if (!w.isOccupied(cx, cy)) continue;
            // The point of the cell's square nearest the centre.
            const double x0 = w.origin_x + cx * w.resolution, y0 = w.origin_y + cy * w.resolution;
            const double nx = std::clamp(x, x0, x0 + w.resolution);
            const double ny = std::clamp(y, y0, y0 + w.resolution);
            if ((nx - x) * (nx - x) + (ny - y) * (ny - y) < r * r) return true;
        }
    }
    return false;
}

namespace {

World fromGrey(const cv::Mat& grey, double resolution, double ox, double oy, int threshold,
               bool negate) {
    World w(grey.cols, grey.rows, resolution, ox, oy);
    for (int row = 0; row < grey.rows; ++row) {
        const int cy = grey.rows - 1 - row;  // image top row = largest y
        for (int cx = 0; cx < grey.cols; ++cx) {
            const int v = grey.at<std::uint8_t>(row, cx);
            w.set(cx, cy, negate ? v > 255 - threshold : v < threshold);
        }
    }
    return w;
}

cv::Mat readGrey(const std::string& path) {
    if (!std::filesystem::is_regular_file(path))
        throw IoError::at(path, 0, "cannot open world image");
    cv::Mat grey = cv::imread(path, cv::IMREAD_GRAYSCALE);
    if (grey.empty()) throw IoError::at(path, 0, "not an image OpenCV can read");
    return grey;
}

}  // namespace

World loadWorldImage(const std::string& path, double resolution, double origin_x, double origin_y) {
    if (!(resolution > 0.0) || !std::isfinite(resolution))
        throw ConfigError("option --resolution: must be > 0 for an image world");
    return fromGrey(readGrey(path), resolution, origin_x, origin_y, 128, false);
}

World loadWorldMapYaml(const std::string& yaml_path) {
    const mrpt::containers::yaml doc = readYamlFile(yaml_path, "map YAML", true);
    try {
        const std::string image = doc["image"].as<std::string>();
        const double res = doc["resolution"].as<double>();
        const auto& origin = doc["origin"].asSequence();
        if (origin.size() < 2) throw IoError::at(yaml_path, 0, "origin needs [x, y, yaw]");
        const double ox = origin[0].as<double>(), oy = origin[1].as<double>();
        const bool negate = doc.has("negate") && doc["negate"].as<int>() != 0;
        const double occ = doc.has("occupied_thresh") ? doc["occupied_thresh"].as<double>() : 0.65;
        if (!(res > 0.0)) throw IoError::at(yaml_path, 0, "resolution must be > 0");
        std::filesystem::path img(image);
        if (img.is_relative()) img = std::filesystem::path(yaml_path).parent_path() / img;
        // map_server: p_occ = (255 - grey) / 255; a wall is p_occ > occupied_thresh.
        const int threshold = static_cast<int>(std::ceil(255.0 * (1.0 - occ)));
        return fromGrey(readGrey(img.string()), res, ox, oy, threshold, negate);
    } catch (const IoError&) {
        throw;
    } catch (const std::exception& e) {
        throw IoError::at(yaml_path, 0, "bad map YAML: " + mrptMessage(e.what()));
    }
}

World loadWorldGridmap(const std::string& path) {
    mrpt::maps::COccupancyGridMap2D grid;
    try {
        mrpt::io::CFileGZInputStream f;
        if (!f.open(path)) throw IoError::at(path, 0, "cannot open gridmap");
        auto archive = mrpt::serialization::archiveFrom(f);
        archive >> grid;
    } catch (const IoError&) {
        throw;
    } catch (const std::exception& e) {
        throw IoError::at(path, 0,
                          "not a serialized COccupancyGridMap2D: " + mrptMessage(e.what()));
    }
    const int w = static_cast<int>(grid.getSizeX()), h = static_cast<int>(grid.getSizeY());
    if (w <= 0 || h <= 0) throw IoError::at(path, 0, "empty gridmap");
    World world(w, h, grid.getResolution(), grid.getXMin(), grid.getYMin());
    for (int cy = 0; cy < h; ++cy)
        for (int cx = 0; cx < w; ++cx)
            world.set(cx, cy, grid.getCell(cx, cy) < 0.5f);  // getCell is p_free
    return world;
}

std::unique_ptr<mrpt::maps::COccupancyGridMap2D> toOccupancyGrid(const World& world) {
    const double r = world.resolution;
    // MRPT rounds the extents to multiples of the resolution; each MRPT cell takes the world
    // cell under its centre, so the two coincide when the origin is such a multiple.
    auto grid = std::make_unique<mrpt::maps::COccupancyGridMap2D>(
        static_cast<float>(world.origin_x), static_cast<float>(world.origin_x + world.sizeX()),
        static_cast<float>(world.origin_y), static_cast<float>(world.origin_y + world.sizeY()),
        static_cast<float>(r));
    const int gw = static_cast<int>(grid->getSizeX()), gh = static_cast<int>(grid->getSizeY());
    for (int gy = 0; gy < gh; ++gy) {
        for (int gx = 0; gx < gw; ++gx) {
            const double x = grid->idx2x(static_cast<std::size_t>(gx));
            const double y = grid->idx2y(static_cast<std::size_t>(gy));
            const int cx = world.cellX(x), cy = world.cellY(y);
            grid->setCell(gx, gy, world.inside(cx, cy) && !world.isOccupied(cx, cy) ? 1.0f : 0.0f);
        }
    }
    return grid;
}

std::vector<float> clearanceMap(const World& world) {
    // Free = non-zero for cv::distanceTransform; a one-cell wall frame stands for the outside.
    cv::Mat free(world.height + 2, world.width + 2, CV_8U, cv::Scalar(0));
    for (int cy = 0; cy < world.height; ++cy)
        for (int cx = 0; cx < world.width; ++cx)
            free.at<std::uint8_t>(cy + 1, cx + 1) = world.isOccupied(cx, cy) ? 0 : 255;
    cv::Mat dist;
    cv::distanceTransform(free, dist, cv::DIST_L2, cv::DIST_MASK_PRECISE);
    std::vector<float> out(world.occupied.size());
    for (int cy = 0; cy < world.height; ++cy)
        for (int cx = 0; cx < world.width; ++cx)
            out[world.index(cx, cy)] =
                dist.at<float>(cy + 1, cx + 1) * static_cast<float>(world.resolution);
    return out;
}

}  // namespace rbpf::sim
