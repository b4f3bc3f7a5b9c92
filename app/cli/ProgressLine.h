#pragma once

#include <chrono>
#include <cstddef>

namespace rbpf::cli {

/// The `rbpf map` progress line on stderr: percent, scans/s, ETA, N_eff. Drawn only when
/// stderr is a terminal (and not --quiet), at most a few times a second.
class ProgressLine {
   public:
    explicit ProgressLine(bool enabled);
    /// `fraction` in [0,1] (negative: unknown); `n_eff` of the last step (NaN: none).
    void update(std::size_t steps, double fraction, double n_eff, std::size_t particles);
    /// Clears the line.
    void finish();

   private:
    bool enabled_;
    bool drawn_ = false;
    std::chrono::steady_clock::time_point start_, last_;
};

}  // namespace rbpf::cli
