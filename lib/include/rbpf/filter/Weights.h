#pragma once

#include <rbpf/filter/Random.h>

#include <cstddef>
#include <vector>

namespace rbpf::filter {

/// E15: normalised weights exp(l_i - l_max) / sum; returns them, and N_eff = 1 / sum w^2 in
/// `n_eff` (1 <= N_eff <= N). Non-finite log-weights get weight 0; if all are non-finite the
/// weights are uniform.
std::vector<double> normaliseLogWeights(const std::vector<double>& log_weights, double& n_eff);

/// Systematic resampling: N indices into `weights` (normalised, size N), non-decreasing, one
/// uniform draw. Each i appears floor(N w_i) or ceil(N w_i) times.
std::vector<std::size_t> systematicIndices(const std::vector<double>& weights, Random& rng);

}  // namespace rbpf::filter
