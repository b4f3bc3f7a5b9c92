#pragma once
// The MRPT part of IcpMatcher, in a library of its own (librbpf-annealed-ga-icp) that the plugin
// loads only when matcher=icp is chosen: MRPT's ICP is in mrpt-slam, whose dependencies
// (mrpt-vision, OpenCV's GUI and Qt among them) would otherwise be loaded, about 26 MB resident,
// by every run of the filter.

#include <rbpf/core/Pose2.h>
#include <rbpf/filter/LikelihoodField.h>
#include <rbpf/map/TiledGrid.h>

namespace rbpf::annealed_ga {

/// The function the library exports (extern "C", kIcpAlignSymbol): MRPT's ICP of `points`
/// placed at `start` against the occupied cells of `grid` near them. Returns false (pose and
/// iterations untouched) when the map has fewer than 3 such cells.
using IcpAlignFn = bool (*)(const map::TiledGrid& grid, const filter::ScanPoints& points,
                            const Pose2& start, Pose2& pose, int& iterations);
inline constexpr const char* kIcpAlignSymbol = "rbpf_annealed_ga_icp_align";

}  // namespace rbpf::annealed_ga
