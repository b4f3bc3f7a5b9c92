#pragma once

#include <rbpf/core/Pose2.h>
#include <rbpf/filter/LikelihoodField.h>
#include <rbpf/map/TiledGrid.h>

#include <functional>

namespace rbpf::annealed_ga {

/// Hill-climbing scan matcher on the likelihood field (ALGORITHM.md E5, GMapping-style
/// optimize(): 6 moves, steps halved when none improves). Stateless and thread-safe.
struct MatchResult {
    Pose2 pose;            ///< x-hat, the best pose found
    double log_l = 0.0;    ///< lambda log L(x-hat)
    double quality = 0.0;  ///< mean hit term at x-hat, in [0, 1]
    int evaluations = 0;   ///< likelihood evaluations (hill climbing) or ICP iterations
};

class ScanMatcher {
   public:
    ScanMatcher(double lstep, double astep, int iterations)
        : lstep_(lstep), astep_(astep), iterations_(iterations) {}

    /// Climbs lambda log L from `start` on `grid` (m, rad, world frame); with a `prior`, climbs
    /// lambda log L + prior(x) instead (log_l and quality are still those of L alone).
    MatchResult match(const filter::LikelihoodField& field, const map::TiledGrid& grid,
                      const filter::ScanPoints& points, const Pose2& start,
                      const std::function<double(const Pose2&)>& prior = {}) const;

    /// Match quality at `pose`: the mean over points of the hit kernel exp(-d^2 / 2 sigma^2),
    /// recovered from the untempered E2 term; 0 when there are no points.
    static double quality(const filter::LikelihoodField& field, const map::TiledGrid& grid,
                          const filter::ScanPoints& points, const Pose2& pose);

   private:
    double lstep_, astep_;
    int iterations_;
};

}  // namespace rbpf::annealed_ga
