#pragma once

#include <cstddef>

namespace rbpf::run {

/// Process resource figures for report.json and `rbpf bench`.
struct ResourceUsage {
    double cpu_seconds = 0.0;  ///< user + system time of this process so far
    /// Peak resident set size of this program so far (since it was exec'd: not the size of the
    /// process that started it, `rbpf bench` for its runs).
    std::size_t peak_rss_bytes = 0;
};

ResourceUsage currentResourceUsage();

}  // namespace rbpf::run
