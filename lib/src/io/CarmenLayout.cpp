#include <rbpf/io/CarmenLayout.h>

#include <cmath>

namespace rbpf::io {

BeamLayout carmenBeamLayout(std::size_t n) {
    const double deg = M_PI / 180.0;
    if (n <= 1) return {0.0, deg};
    // Even counts: n beams of 180/n deg from -90 (the fan stops one step short of +90).
    // Odd counts: both ends included.
    const double inc =
        (n % 2 == 0) ? 180.0 / static_cast<double>(n) : 180.0 / static_cast<double>(n - 1);
    return {-90.0 * deg, inc * deg};
}

}  // namespace rbpf::io
