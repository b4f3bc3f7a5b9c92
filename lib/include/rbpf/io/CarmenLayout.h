#pragma once

#include <cstddef>

namespace rbpf::io {

/// Beam angles of a CARMEN FLASER/RLASER fan of `n` beams over 180 degrees (datasets README):
/// even n starts at -90 deg with spacing 180/n deg; odd n spans -90..+90 deg inclusive.
struct BeamLayout {
    double angle_min = 0.0;        ///< radians
    double angle_increment = 0.0;  ///< radians, > 0
};
BeamLayout carmenBeamLayout(std::size_t n);

/// Maximum range assumed for a CARMEN laser when no PARAM line gives it (metres).
constexpr double kCarmenDefaultMaxRange = 81.92;

}  // namespace rbpf::io
