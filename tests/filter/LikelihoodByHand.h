// The likelihood field written out by hand (ALGORITHM.md E2), for the likelihood-field tests.
#pragma once

#include <rbpf/filter/LikelihoodField.h>

#include <algorithm>
#include <cmath>

namespace rbpf::test {

/// log(z_hit exp(-d^2 / (2 sigma^2)) + z_random / z_max), d capped at max_corr_dist.
inline double thrunTerm(const filter::LikelihoodParams& p, double d) {
    d = std::min(d, p.max_corr_dist);
    return std::log(p.z_hit * std::exp(-d * d / (2 * p.std_hit * p.std_hit)) +
                    p.z_random / p.z_max);
}

}  // namespace rbpf::test
