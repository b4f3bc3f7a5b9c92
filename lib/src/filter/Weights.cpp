#include <rbpf/filter/Weights.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace rbpf::filter {

std::vector<double> normaliseLogWeights(const std::vector<double>& log_weights, double& n_eff) {
    const std::size_t n = log_weights.size();
    std::vector<double> w(n, 0.0);
    if (n == 0) {
        n_eff = 0.0;
        return w;
    }
    double l_max = -std::numeric_limits<double>::infinity();
    for (double l : log_weights)
        if (std::isfinite(l)) l_max = std::max(l_max, l);
    if (!std::isfinite(l_max)) {
        std::fill(w.begin(), w.end(), 1.0 / static_cast<double>(n));
        n_eff = static_cast<double>(n);
        return w;
    }
    // ALGORITHM.md E15.
    double sum = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
        w[i] = std::isfinite(log_weights[i]) ? std::exp(log_weights[i] - l_max) : 0.0;
        sum += w[i];
    }
    double sq = 0.0;
    for (double& v : w) {
        v /= sum;
        sq += v * v;
    }
    n_eff = std::clamp(1.0 / sq, 1.0, static_cast<double>(n));
    return w;
}

std::vector<std::size_t> systematicIndices(const std::vector<double>& weights, Random& rng) {
    const std::size_t n = weights.size();
    std::vector<std::size_t> idx;
    idx.reserve(n);
    if (n == 0) return idx;
    // Pointers (u0 + j) / N against the cumulative weights, in units of 1/N.
    const double u0 = rng.uniform();
    double cum = 0.0;
    std::size_t i = 0;
    for (std::size_t j = 0; j < n; ++j) {
        const double target = (u0 + static_cast<double>(j)) / static_cast<double>(n);
        while (i + 1 < n && cum + weights[i] <= target) {
            cum += weights[i];
            ++i;
        }
        idx.push_back(i);
    }
    return idx;
}

}  // namespace rbpf::filter
