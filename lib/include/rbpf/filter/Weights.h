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

/// Adaptive tempering by the conditional effective sample size (Zhou, Johansen & Aston 2016):
/// the largest gamma in [0, 1] with CESS(gamma) >= `target` N, where, for the normalised
/// previous weights W (from `prev_log_weights`) and this step's log increments v,
///   CESS(gamma) = N (sum_i W_i e^{gamma v_i})^2 / sum_i W_i e^{2 gamma v_i}.
/// CESS(0) = N and CESS falls with gamma, so a bisection finds it (to 1e-4). Increments that are
/// not finite count as weight 0 at every gamma > 0 and are left out of the search; `target`
/// <= 0 or >= 1 returns 1 (no tempering) or 0 (increments ignored).
double cessTemperingExponent(const std::vector<double>& prev_log_weights,
                             const std::vector<double>& increments, double target);

}  // namespace rbpf::filter
