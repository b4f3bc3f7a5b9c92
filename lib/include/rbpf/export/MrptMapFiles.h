#pragma once
// The map in MRPT's own files, for its tools (RawLogViewer, pf-localization, SceneViewer3D):
// map.gridmap, the COccupancyGridMap2D serialised and gzip-compressed as MRPT writes .gridmap
// files; map.simplemap, a CSimpleMap of the final path's poses, each with the scan taken there.

#include <rbpf/core/Pose2.h>

#include <memory>
#include <string>
#include <vector>

namespace mrpt::maps {
class COccupancyGridMap2D;
}
namespace mrpt::obs {
class CObservation2DRangeScan;
}

namespace rbpf::exporter {

/// Throws IoError naming `path` when it cannot be written.
void writeGridmap(const mrpt::maps::COccupancyGridMap2D& grid, const std::string& path);

/// `path[i]` with `scans[i]` (the same length; a null scan is left out). Throws IoError naming
/// `path` when it cannot be written, RuntimeError when the lengths differ.
void writeSimplemap(
    const std::vector<TimedPose>& path,
    const std::vector<std::shared_ptr<const mrpt::obs::CObservation2DRangeScan>>& scans,
    const std::string& file);

}  // namespace rbpf::exporter
