#include <rbpf/core/Errors.h>
#include <rbpf/export/OctomapExport.h>

#include <mrpt/maps/COccupancyGridMap2D.h>
#include <octomap/OcTree.h>

#include <algorithm>
#include <cmath>
#include <fstream>

namespace rbpf::exporter {

void writeOctomap(const mrpt::maps::COccupancyGridMap2D& grid, const std::string& path,
                  const OctomapParams& params) {
    if (!(params.column_height > 0.0) || !std::isfinite(params.column_height))
        throw ConfigError("octomap.column_height: must be a positive number of metres");
    // Reuse the image classification so map.png and map.bt agree cell for cell.
    const GreyImage image = rasterizeMap(grid, params.thresholds);
    const double res = static_cast<double>(grid.getResolution());
    octomap::OcTree tree(res);
    const float occupied_logodds = tree.getClampingThresMaxLog();
    const float free_logodds = tree.getClampingThresMinLog();
    const int layers = std::max(1, static_cast<int>(std::lround(params.column_height / res)));

    for (int row = 0; row < image.height; ++row) {
        const int cy = image.height - 1 - row;
        const double y = static_cast<double>(grid.idx2y(static_cast<std::size_t>(cy)));
        for (int cx = 0; cx < image.width; ++cx) {
            const std::uint8_t grey = image.at(row, cx);
            if (grey == kGreyUnknown) continue;
            const double x = static_cast<double>(grid.idx2x(static_cast<std::size_t>(cx)));
            // Voxel centres at (k + 0.5) * res keep every point inside its own voxel.
            if (grey == kGreyFree) {
                tree.setNodeValue(x, y, 0.5 * res, free_logodds, true);
                continue;
            }
            for (int k = 0; k < layers; ++k)
                tree.setNodeValue(x, y, (k + 0.5) * res, occupied_logodds, true);
        }
    }
    tree.updateInnerOccupancy();
    // Open the stream here: OctoMap's own file overload reports failures on stderr.
    std::ofstream out(path, std::ios::binary);
    if (!out) throw IoError::at(path, 0, "cannot write file");
    if (!tree.writeBinary(out) || !out.flush()) throw IoError::at(path, 0, "write failed");
}

}  // namespace rbpf::exporter
