#include <rbpf/io/ScanNormalization.h>

#include <cmath>

namespace rbpf::io {

void flagBeams(Scan& scan, const SourceOptions& options) {
    const float min_range = static_cast<float>(options.min_range);
    scan.valid.assign(scan.ranges.size(), 0);
    for (std::size_t k = 0; k < scan.ranges.size(); ++k) {
        const float r = scan.ranges[k];
        // A reading at the sensor's maximum is "no return", not an obstacle there.
        const bool ok = std::isfinite(r) && r >= min_range && r > 0.0f &&
                        (scan.max_range <= 0.0f || r < scan.max_range);
        scan.valid[k] = ok ? 1 : 0;
    }
    const float usable = static_cast<float>(options.max_usable_range);
    scan.max_usable_range = usable > 0.0f && (scan.max_range <= 0.0f || usable < scan.max_range)
                                ? usable
                                : scan.max_range;
}

}  // namespace rbpf::io
