#pragma once

#include <cstddef>

namespace rbpf::run {

/// Process resource figures for report.json and `rbpf bench`.
struct ResourceUsage {
    double cpu_seconds = 0.0;        ///< user + system time of this process so far
    std::size_t peak_rss_bytes = 0;  ///< peak resident set size so far
};

ResourceUsage currentResourceUsage();

}  // namespace rbpf::run
