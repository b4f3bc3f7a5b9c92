#pragma once

#include <rbpf/core/Pose2.h>

#include <string>
#include <vector>

namespace rbpf::exporter {

/// Writes `timestamp x y theta` lines (seconds, metres, radians; %.6f each) after a '#' header
/// comment; the format rbpf::eval::readTrajectory reads back. Throws IoError naming `path` when the
/// file cannot be written.
void writeTrajectory(const std::string& path, const std::vector<TimedPose>& poses);

/// Writes the TUM RGB-D format `t x y z qx qy qz qw` (z = 0, rotation about +z as a unit
/// quaternion), for tools such as evo. Throws IoError naming `path` on failure.
void writeTum(const std::string& path, const std::vector<TimedPose>& poses);

}  // namespace rbpf::exporter
