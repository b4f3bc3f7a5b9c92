#pragma once

// MRPT's scan observations and our Steps, both ways: what reading a rawlog, writing one and
// MRPT's own filter need.

#include <rbpf/io/Scan.h>
#include <rbpf/io/Source.h>
#include <rbpf/io/Step.h>

#include <memory>
#include <string>

namespace mrpt::obs {
class CObservation2DRangeScan;
}
namespace mrpt::serialization {
class CSerializable;
}

namespace rbpf::io {

/// Normalises an MRPT scan in place: beams made counter-clockwise (a rightToLeft=false scan is
/// reversed), NaN/inf/negative/< min_range and >= maxRange beams flagged invalid. Returns the
/// same scan as an io::Scan (angles follow MRPT's convention: -aperture/2 + k*aperture/(N-1)).
Scan normalizeObservation(mrpt::obs::CObservation2DRangeScan& obs, const SourceOptions& options);

/// An MRPT observation equivalent to `scan` (same world-frame beam directions): rightToLeft,
/// aperture (N-1)*increment, sensor yaw shifted so MRPT's centred fan matches angle_min.
/// Invalid beams keep their range value (max_range when not finite) with validity false.
/// scanObjectBytes (rbpf/io/MrptObjectBytes.h) writes the same object's bytes without MRPT.
std::shared_ptr<mrpt::obs::CObservation2DRangeScan> makeObservation(const Scan& scan,
                                                                    const std::string& label);

/// What MRPT's CArchive writes for `object`.
ObjectBytes objectBytes(const mrpt::serialization::CSerializable& object);

/// The step's scan as MRPT's observation: its `observation` read back, or, when it has none,
/// makeObservation(step.scan, step.sensor_label). RuntimeError when the bytes do not hold a
/// CObservation2DRangeScan.
std::shared_ptr<mrpt::obs::CObservation2DRangeScan> observationOf(const Step& step);

}  // namespace rbpf::io
