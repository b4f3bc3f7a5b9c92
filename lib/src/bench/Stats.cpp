#include <rbpf/bench/Stats.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace rbpf::bench {

double tQuantile975(std::size_t dof) {
    // Standard table values of t_{0.975, nu} for nu = 1..30.
    static const double kTable[30] = {
        12.7062, 4.3027, 3.1824, 2.7764, 2.5706, 2.4469, 2.3646, 2.3060, 2.2622, 2.2281,
        2.2010,  2.1788, 2.1604, 2.1448, 2.1314, 2.1199, 2.1098, 2.1009, 2.0930, 2.0860,
        2.0796,  2.0739, 2.0687, 2.0639, 2.0595, 2.0555, 2.0518, 2.0484, 2.0452, 2.0423};
    if (dof == 0) return std::numeric_limits<double>::quiet_NaN();
    if (dof <= 30) return kTable[dof - 1];
    // Cornish-Fisher expansion of the t quantile around the normal one (z = 1.959964).
    const double z = 1.959963985, nu = static_cast<double>(dof);
    const double z3 = z * z * z, z5 = z3 * z * z, z7 = z5 * z * z;
    return z + (z3 + z) / (4 * nu) + (5 * z5 + 16 * z3 + 3 * z) / (96 * nu * nu) +
           (3 * z7 + 19 * z5 + 17 * z3 - 15 * z) / (384 * nu * nu * nu);
}

Interval meanInterval95(const std::vector<double>& samples) {
    Interval r;
    double sum = 0.0;
    for (double v : samples)
        if (std::isfinite(v)) {
            sum += v;
            ++r.n;
        }
    const double nan = std::numeric_limits<double>::quiet_NaN();
    if (r.n == 0) return {nan, nan, 0};
    r.mean = sum / static_cast<double>(r.n);
    if (r.n < 2) {
        r.half_width = nan;
        return r;
    }
    double ss = 0.0;
    for (double v : samples)
        if (std::isfinite(v)) ss += (v - r.mean) * (v - r.mean);
    const double s = std::sqrt(ss / static_cast<double>(r.n - 1));
    r.half_width = tQuantile975(r.n - 1) * s / std::sqrt(static_cast<double>(r.n));
    return r;
}

Spread spreadOf(const std::vector<double>& samples, double limit) {
    std::vector<double> v;
    for (double x : samples)
        if (std::isfinite(x)) v.push_back(x);
    Spread s;
    s.n = v.size();
    if (v.empty()) {
        s.mean = s.median = s.worst = std::numeric_limits<double>::quiet_NaN();
        return s;
    }
    std::sort(v.begin(), v.end());
    double sum = 0.0;
    for (double x : v) {
        sum += x;
        s.over += x > limit ? 1 : 0;
    }
    s.mean = sum / static_cast<double>(v.size());
    const std::size_t h = v.size() / 2;
    s.median = v.size() % 2 ? v[h] : 0.5 * (v[h - 1] + v[h]);
    s.worst = v.back();
    return s;
}

}  // namespace rbpf::bench
