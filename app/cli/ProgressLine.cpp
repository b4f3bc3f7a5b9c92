#include "ProgressLine.h"

#include <unistd.h>

#include <cmath>
#include <cstdio>

namespace rbpf::cli {

ProgressLine::ProgressLine(bool enabled)
    : enabled_(enabled && isatty(STDERR_FILENO)),
      start_(std::chrono::steady_clock::now()),
      last_(start_) {}

void ProgressLine::update(std::size_t steps, double fraction, double n_eff, std::size_t particles) {
    if (!enabled_) return;
    const auto now = std::chrono::steady_clock::now();
    if (drawn_ && now - last_ < std::chrono::milliseconds(200)) return;
    last_ = now;
    const double elapsed = std::chrono::duration<double>(now - start_).count();
    const double rate = elapsed > 0 ? static_cast<double>(steps) / elapsed : 0.0;
    char eta[32] = "--:--";
    if (fraction > 0.001 && fraction <= 1.0) {
        const long s = std::lround(elapsed * (1.0 - fraction) / fraction);
        std::snprintf(eta, sizeof eta, "%ld:%02ld", s / 60, s % 60);
    }
    std::fprintf(stderr, "\r\033[K[%3.0f%%] %zu scans  %.1f scans/s  ETA %s  Neff %.1f/%zu",
                 fraction >= 0 ? 100.0 * fraction : 0.0, steps, rate, eta,
                 std::isnan(n_eff) ? 0.0 : n_eff, particles);
    std::fflush(stderr);
    drawn_ = true;
}

void ProgressLine::finish() {
    if (enabled_ && drawn_) std::fputs("\r\033[K", stderr);
    drawn_ = false;
}

}  // namespace rbpf::cli
