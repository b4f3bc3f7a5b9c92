#pragma once

#include <rbpf/core/Pose2.h>
#include <rbpf/io/Scan.h>

#include <cstddef>
#include <memory>

namespace mrpt::obs {
class CObservation2DRangeScan;
}

namespace rbpf::io {

/// One unit of work for an engine: a scan and the odometry pose interpolated to its time.
struct Step {
    std::size_t index = 0;   ///< 0-based position in the source
    double timestamp = 0.0;  ///< seconds (scan time)
    Pose2 odometry;          ///< odometry pose at `timestamp`
    bool has_odometry = false;
    Scan scan;  ///< normalised scan
    /// The original MRPT observation (normalised the same way), for writers and viewers.
    std::shared_ptr<const mrpt::obs::CObservation2DRangeScan> observation;
};

}  // namespace rbpf::io
