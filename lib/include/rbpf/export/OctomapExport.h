#pragma once

#include <rbpf/export/MapImage.h>

#include <string>

namespace rbpf::map {
struct GridCells;
}

namespace rbpf::exporter {

/// The 2D grid extruded to 3D for OctoMap viewers: each occupied cell becomes a column of
/// occupied voxels from z = 0 up to column_height (metres), each free cell one free voxel at
/// z = 0 (the floor); unknown cells stay unknown. Voxel size = the grid resolution.
struct OctomapParams {
    double column_height = 1.0;  ///< metres; at least one voxel is written
    MapImageParams thresholds;   ///< the same occupied/free classification as the images
};

/// Writes `path` as a binary OctoMap (.bt): the file octomap::OcTree::writeBinary writes for these
/// voxels, made without building the tree (its memory grows with the cells; the file's with the
/// nodes left after pruning). Throws ConfigError for a non-positive or non-finite column_height or
/// one of more voxels than the tree holds, IoError naming `path` when it cannot be written or the
/// map reaches beyond OctoMap's key range (32768 voxels either side of the origin).
void writeOctomap(const map::GridCells& grid, const std::string& path,
                  const OctomapParams& params = {});

}  // namespace rbpf::exporter
