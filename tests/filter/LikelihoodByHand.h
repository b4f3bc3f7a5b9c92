// The likelihood field written out by hand (ALGORITHM.md E2), for the likelihood-field tests.
#pragma once

#include <rbpf/filter/LikelihoodField.h>
#include <rbpf/map/TiledGrid.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace rbpf::test {

/// log(z_hit exp(-d^2 / (2 sigma^2)) + z_random / z_max), d capped at max_corr_dist.
inline double thrunTerm(const filter::LikelihoodParams& p, double d) {
    d = std::min(d, p.max_corr_dist);
    return std::log(p.z_hit * std::exp(-d * d / (2 * p.std_hit * p.std_hit)) +
                    p.z_random / p.z_max);
}

/// Brute force over every cell: the distance from (wx, wy) to the nearest occupied cell's mean
/// endpoint, or its centre when it has none (grids without hit means, cells marked by hand).
inline double nearestObstacle(const map::TiledGrid& g, double wx, double wy) {
    int x0, y0, x1, y1;
    double best = std::numeric_limits<double>::infinity();
    if (!g.bounds(x0, y0, x1, y1)) return best;
    const double res = g.resolution();
    for (int cy = y0; cy < y1; ++cy)
        for (int cx = x0; cx < x1; ++cx) {
            if (!g.occupied(cx, cy)) continue;
            double mx = (cx + 0.5) * res, my = (cy + 0.5) * res;
            g.hitMean(cx, cy, mx, my);
            best = std::min(best, std::hypot(mx - wx, my - wy));
        }
    return best;
}

}  // namespace rbpf::test
