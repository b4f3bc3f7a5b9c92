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

namespace {

/// CESS(gamma) / N for normalised previous weights `w` and finite increments `v`.
double cessFraction(const std::vector<double>& w, const std::vector<double>& v, double gamma) {
    double top = -std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < v.size(); ++i)
        if (w[i] > 0.0) top = std::max(top, gamma * v[i]);
    double s1 = 0.0, s2 = 0.0;
    for (std::size_t i = 0; i < v.size(); ++i) {
        if (!(w[i] > 0.0)) continue;
        const double e = std::exp(gamma * v[i] - top);
        s1 += w[i] * e;
        s2 += w[i] * e * e;
    }
    return s2 > 0.0 ? s1 * s1 / s2 : 1.0;
}

}  // namespace

double cessTemperingExponent(const std::vector<double>& prev_log_weights,
                             const std::vector<double>& increments, double target) {
    if (target <= 0.0) return 1.0;
    if (target >= 1.0) return 0.0;
    const std::size_t n = std::min(prev_log_weights.size(), increments.size());
    std::vector<double> lw(n), v(n);
    for (std::size_t i = 0; i < n; ++i) {
        const bool ok = std::isfinite(increments[i]);
        lw[i] = ok ? prev_log_weights[i] : -std::numeric_limits<double>::infinity();
        v[i] = ok ? increments[i] : 0.0;
    }
    double unused = 0.0;
    const std::vector<double> w = normaliseLogWeights(lw, unused);
    if (cessFraction(w, v, 1.0) >= target) return 1.0;
    double lo = 0.0, hi = 1.0;  // CESS(lo) >= target > CESS(hi)
    while (hi - lo > 1e-4) {
        const double mid = 0.5 * (lo + hi);
        (cessFraction(w, v, mid) >= target ? lo : hi) = mid;
    }
    return lo;
}

}  // namespace rbpf::filter
