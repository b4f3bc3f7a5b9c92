#pragma once

#include <cstdint>

namespace rbpf::filter {

/// The project's own seeded generator (xoshiro256** state, seeded by SplitMix64), so results are
/// the same bit for bit on every run and standard library. Not thread-safe: one per thread or
/// per particle (see stream()).
class Random {
   public:
    explicit Random(std::uint64_t seed = 1);

    /// An independent generator for (seed, a, b), e.g. (engine seed, step, particle): the same
    /// triple always gives the same sequence, whatever thread uses it.
    static Random stream(std::uint64_t seed, std::uint64_t a, std::uint64_t b);

    std::uint64_t next();
    /// Uniform in [0, 1).
    double uniform();
    /// Uniform in [lo, hi).
    double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
    /// Uniform integer in [0, n), n > 0.
    std::uint64_t below(std::uint64_t n);
    /// Standard normal (Box-Muller, the second value cached).
    double normal();
    double normal(double mean, double stddev) { return mean + stddev * normal(); }

   private:
    std::uint64_t s_[4];
    double cached_normal_ = 0.0;
    bool has_cached_ = false;
};

}  // namespace rbpf::filter
