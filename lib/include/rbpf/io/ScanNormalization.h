#pragma once

#include <rbpf/io/Scan.h>
#include <rbpf/io/Source.h>

#include <memory>
#include <string>

namespace mrpt::obs {
class CObservation2DRangeScan;
}

namespace rbpf::io {

/// Normalises an MRPT scan in place: beams made counter-clockwise (a rightToLeft=false scan is
/// reversed), NaN/inf/negative/< min_range and >= maxRange beams flagged invalid. Returns the
/// same scan as an io::Scan (angles follow MRPT's convention: -aperture/2 + k*aperture/(N-1)).
Scan normalizeObservation(mrpt::obs::CObservation2DRangeScan& obs, const SourceOptions& options);

/// Flags each beam of `scan` (ranges, max_range set) and sets max_usable_range from `options`.
void flagBeams(Scan& scan, const SourceOptions& options);

/// An MRPT observation equivalent to `scan` (same world-frame beam directions): rightToLeft,
/// aperture (N-1)*increment, sensor yaw shifted so MRPT's centred fan matches angle_min.
/// Invalid beams keep their range value (max_range when not finite) with validity false.
std::shared_ptr<mrpt::obs::CObservation2DRangeScan> makeObservation(const Scan& scan,
                                                                    const std::string& label);

}  // namespace rbpf::io
