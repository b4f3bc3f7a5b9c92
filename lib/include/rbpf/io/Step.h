#pragma once

#include <rbpf/core/Pose2.h>
#include <rbpf/io/Scan.h>

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace rbpf::io {

/// One MRPT object as MRPT's CArchive writes it (class name, version, fields): what MRPT's files
/// (rawlogs, map.simplemap) hold.
using ObjectBytes = std::vector<std::uint8_t>;

/// One unit of work for an engine: a scan and the odometry pose interpolated to its time.
struct Step {
    std::size_t index = 0;   ///< 0-based position in the source
    double timestamp = 0.0;  ///< seconds (scan time)
    Pose2 odometry;          ///< odometry pose at `timestamp`
    bool has_odometry = false;
    Scan scan;                 ///< normalised scan
    std::string sensor_label;  ///< the scan's sensor ("" when the log names none)
    /// The scan as an MRPT CObservation2DRangeScan, serialized (normalised the same way): what
    /// map.simplemap and rawlogs written from the Step hold. Null when the source gives none.
    std::shared_ptr<const ObjectBytes> observation;
};

}  // namespace rbpf::io
