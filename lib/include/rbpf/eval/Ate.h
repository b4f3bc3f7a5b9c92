#pragma once

#include <rbpf/core/Pose2.h>
#include <rbpf/eval/TimeIndex.h>

#include <cstddef>
#include <vector>

namespace rbpf::eval {

/// Absolute trajectory error of position after the best SE(2) alignment (metres).
/// Statistics are NaN when nothing matched.
struct AteResult {
    double rmse = 0.0;
    double mean = 0.0;
    double median = 0.0;
    double max = 0.0;
    std::size_t matched = 0;    ///< estimate poses paired with a reference pose
    std::size_t unmatched = 0;  ///< estimate poses with no reference pose within the tolerance
    Pose2 alignment;            ///< applied to the estimate: reference ~ alignment (+) estimate
    std::size_t reference_repeats = 0;  ///< reference poses sharing their timestamp with another
    /// Per matched estimate pose, in the estimate's order: its index in the estimate, its
    /// position error after the alignment (what the statistics above summarise) and its heading
    /// error after the alignment (rad, wrapped).
    std::vector<std::size_t> indices;
    std::vector<double> errors, heading_errors;

    /// By time unless reference poses share timestamps.
    Pairing pairing() const { return reference_repeats > 0 ? Pairing::Order : Pairing::Time; }
};

/// The rigid SE(2) transform T minimising sum |T(a_i) - b_i|^2 over paired positions
/// (closed-form least squares; rotation 0 when the points are degenerate). Sizes must match;
/// empty input gives the identity.
Pose2 alignSE2(const std::vector<Pose2>& a, const std::vector<Pose2>& b);

/// ATE of `estimate` against `reference`, its poses paired as ReferencePairing says (by
/// nearest timestamp within `tolerance` seconds, the radish .ref.txt timestamps being the scan
/// timestamps, or by scan order when the reference's times repeat).
AteResult computeAte(const std::vector<TimedPose>& estimate,
                     const std::vector<TimedPose>& reference, double tolerance = 1e-3);

}  // namespace rbpf::eval
