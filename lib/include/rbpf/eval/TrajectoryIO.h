#pragma once

#include <rbpf/core/Pose2.h>

#include <string>
#include <vector>

namespace rbpf::eval {

/// One relative-pose relation (Kummerle et al. 2009): the pose at t2 in the frame of the pose
/// at t1 (metres, radians).
struct Relation {
    double t1 = 0.0;
    double t2 = 0.0;
    Pose2 delta;
};

/// Reads `timestamp x y theta` lines (seconds, metres, radians); '#' starts a comment, blank lines
/// are skipped, extra columns are errors. Throws IoError naming the file and line for an
/// unreadable file, a malformed or non-finite field. Order is kept as in the file.
/// (Writers: rbpf/export/TrajectoryWriter.h.)
std::vector<TimedPose> readTrajectory(const std::string& path);

/// Reads a relations file, `t1 t2 x y z roll pitch yaw` per line (z, roll and pitch must be
/// present and are ignored in 2D); comments and blank lines as above. IoError naming file and line.
std::vector<Relation> readRelations(const std::string& path);

}  // namespace rbpf::eval
