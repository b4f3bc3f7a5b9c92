#pragma once

#include <cstddef>
#include <vector>

namespace rbpf::bench {

/// Mean and two-sided 95 % Student-t confidence interval of a sample (over seeds).
/// With n < 2 the half width is NaN; with n = 0 the mean is NaN too. NaN samples are ignored.
struct Interval {
    double mean = 0.0;
    double half_width = 0.0;  ///< t_{0.975, n-1} * s / sqrt(n), s the sample standard deviation
    std::size_t n = 0;
    double low() const { return mean - half_width; }
    double high() const { return mean + half_width; }
};

/// t_{0.975, dof}: the 97.5 % quantile of Student's t with `dof` >= 1 degrees of freedom
/// (exact table to 30, Cornish-Fisher expansion beyond, error < 1e-4).
double tQuantile975(std::size_t dof);

/// The 95 % t-interval of the finite values in `samples`.
Interval meanInterval95(const std::vector<double>& samples);

/// Mean, median, largest and how many exceed a limit, over the finite values of a sample.
struct Spread {
    std::size_t n = 0;
    double mean = 0.0, median = 0.0, worst = 0.0;  ///< NaN when n = 0
    std::size_t over = 0;                          ///< values > the limit
};

/// The Spread of the finite values in `samples`, counting those above `limit`.
Spread spreadOf(const std::vector<double>& samples, double limit);

}  // namespace rbpf::bench
