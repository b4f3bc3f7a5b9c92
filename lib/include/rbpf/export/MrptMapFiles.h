#pragma once
// The map in MRPT's own files, for its tools (RawLogViewer, pf-localization, SceneViewer3D):
// map.gridmap, the COccupancyGridMap2D serialised and gzip-compressed as MRPT writes .gridmap
// files; map.simplemap, a CSimpleMap of the final path's poses, each with the scan taken there.
// Both are written without MRPT (rbpf/io/MrptObjectBytes.h): once decompressed, the bytes
// MRPT's own writers give.

#include <rbpf/core/Pose2.h>
#include <rbpf/io/Step.h>
#include <rbpf/map/GridCells.h>

#include <memory>
#include <string>
#include <vector>

namespace rbpf::exporter {

/// `grid` as MRPT's COccupancyGridMap2D with its default options. Throws IoError naming `path`
/// when it cannot be written, RuntimeError when `grid` has no cells.
void writeGridmap(const map::GridCells& grid, const std::string& path);

/// `path[i]` with `scans[i]` (the same length; a null scan is left out), each pose with no
/// uncertainty (a CPose3DPDFGaussian of zero covariance) and its scan alone in a CSensoryFrame.
/// A scan is one serialized CObservation2DRangeScan (io::scanObjectBytes, or what MRPT wrote
/// for an observation read from a rawlog), written as it is. Throws IoError naming `file` when
/// it cannot be written, RuntimeError when the lengths differ or a scan's bytes are not such an
/// object.
void writeSimplemap(const std::vector<TimedPose>& path,
                    const std::vector<std::shared_ptr<const io::ObjectBytes>>& scans,
                    const std::string& file);

}  // namespace rbpf::exporter
