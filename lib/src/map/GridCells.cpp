#include <rbpf/core/Errors.h>
#include <rbpf/map/GridCells.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace rbpf::map {

namespace {

// MRPT's CLogOddsGridMapLUT<int8_t>, computed the way it computes it: 16 per unit of log-odds.
constexpr double kLogOddsScale = 16.0;
constexpr int kP2lSize = kCellMax;  // MRPT's P2LTABLE_SIZE for 8-bit cells

struct Tables {
    std::array<float, 256> l2p{};  ///< by value - kCellMin
    std::array<GridCells::Cell, kP2lSize + 1> p2l{};
    Tables() {
        for (int i = kCellMin; i <= kCellMax; ++i)
            l2p[static_cast<std::size_t>(i - kCellMin)] =
                static_cast<float>(1.0f / (1.0f + std::exp(-i * (1.0 / kLogOddsScale))));
        for (int j = 0; j <= kP2lSize; ++j) {
            const double p = std::min(1.0 - 1e-14, std::max(1e-14, j * (1.0 / kP2lSize)));
            // MRPT rounds with the SSE conversion: to nearest, ties to even.
            int l =
                static_cast<int>(std::nearbyint((std::log(p) - std::log(1 - p)) * kLogOddsScale));
            l = std::clamp(l, kCellMin, kCellMax);
            p2l[static_cast<std::size_t>(j)] = static_cast<GridCells::Cell>(l);
        }
    }
};

const Tables& tables() {
    static const Tables t;
    return t;
}

// mrpt::round, which setSize's unqualified round() resolves to (not std::round): the float
// widened to double and converted by SSE's cvtsd2si, so to nearest with ties to even, and
// INT_MIN when out of int's range.
int mrptRound(float v) {
    const double d = std::nearbyint(static_cast<double>(v));
    if (!(d >= -2147483648.0 && d < 2147483648.0)) return std::numeric_limits<int>::min();
    return static_cast<int>(d);
}

}  // namespace

float cellFreeProbability(GridCells::Cell value) {
    return tables().l2p[static_cast<std::size_t>(std::max<int>(value, kCellMin) - kCellMin)];
}

GridCells::Cell freeProbabilityCell(float p_free) {
    return tables().p2l[static_cast<unsigned>(p_free * static_cast<float>(kP2lSize))];
}

GridCells unknownGrid(float x_min, float x_max, float y_min, float y_max, float resolution) {
    if (!(resolution > 0.0f) || !(x_max > x_min) || !(y_max > y_min))
        throw RuntimeError("a grid needs a resolution > 0 and a box of positive size");
    GridCells g;
    // As COccupancyGridMap2D::setSize: the bounds rounded to whole cells (a half cell to the
    // even one), in float.
    const auto whole = [resolution](float v) {
        return resolution * static_cast<float>(mrptRound(v / resolution));
    };
    g.resolution = resolution;
    g.x_min = whole(x_min);
    g.y_min = whole(y_min);
    g.x_max = whole(x_max);
    g.y_max = whole(y_max);
    g.size_x = static_cast<std::uint32_t>(mrptRound((g.x_max - g.x_min) / resolution));
    g.size_y = static_cast<std::uint32_t>(mrptRound((g.y_max - g.y_min) / resolution));
    g.cells.assign(std::size_t{g.size_x} * g.size_y, freeProbabilityCell(0.5f));
    return g;
}

}  // namespace rbpf::map
