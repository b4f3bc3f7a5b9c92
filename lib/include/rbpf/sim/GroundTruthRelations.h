#pragma once

#include <rbpf/core/Pose2.h>
#include <rbpf/eval/TrajectoryIO.h>

#include <cstddef>
#include <string>
#include <vector>

namespace rbpf::sim {

/// Relations from each pose to the poses `offsets` later (the Radish .relations: 1, 2, 5),
/// with the exact relative pose x_i^-1 (+) x_j of the ground truth.
std::vector<eval::Relation> localRelations(const std::vector<TimedPose>& truth,
                                           const std::vector<std::size_t>& offsets = {1, 2, 5});

/// Loop relations (the Radish .loops): pairs i < j with j - i >= min_gap and positions closer
/// than max_distance (m). When there are more than `max_count`, an evenly strided subset in
/// (i, j) order is kept. Spatially hashed: near-linear in the number of poses.
std::vector<eval::Relation> loopRelations(const std::vector<TimedPose>& truth,
                                          double max_distance = 1.5, std::size_t min_gap = 30,
                                          std::size_t max_count = 0 /* 0: one per pose */);

/// Writes the Kummerle et al. 2009 format `t1 t2 x y z roll pitch yaw` (z, roll, pitch = 0;
/// %.6f), readable by rbpf::eval::readRelations. IoError naming `path` on failure.
void writeRelations(const std::string& path, const std::vector<eval::Relation>& relations);

}  // namespace rbpf::sim
