#include <rbpf/core/Errors.h>
#include <rbpf/io/MrptTime.h>
#include <rbpf/io/ScanNormalization.h>
#include <rbpf/mrpt/Observations.h>

#include <mrpt/io/CMemoryStream.h>
#include <mrpt/obs/CObservation2DRangeScan.h>
#include <mrpt/poses/CPose3D.h>
#include <mrpt/serialization/CArchive.h>

#include <algorithm>
#include <cmath>

namespace rbpf::io {

Scan normalizeObservation(mrpt::obs::CObservation2DRangeScan& obs, const SourceOptions& options) {
    const std::size_t n = obs.getScanSize();
    if (!obs.rightToLeft) {
        // Reverse to counter-clockwise order; MRPT's angle formula then matches unchanged.
        for (std::size_t a = 0, b = n ? n - 1 : 0; a < b; ++a, --b) {
            const float ra = obs.getScanRange(a), rb = obs.getScanRange(b);
            const bool va = obs.getScanRangeValidity(a), vb = obs.getScanRangeValidity(b);
            obs.setScanRange(a, rb);
            obs.setScanRange(b, ra);
            obs.setScanRangeValidity(a, vb);
            obs.setScanRangeValidity(b, va);
            if (obs.hasIntensity()) {
                const int ia = obs.getScanIntensity(a), ib = obs.getScanIntensity(b);
                obs.setScanIntensity(a, ib);
                obs.setScanIntensity(b, ia);
            }
        }
        obs.rightToLeft = true;
    }
    Scan scan;
    scan.timestamp = toSeconds(obs.timestamp);
    scan.sensor_pose = {obs.sensorPose.x(), obs.sensorPose.y(), obs.sensorPose.yaw()};
    scan.max_range = obs.maxRange;
    if (n >= 2) {
        scan.angle_min = -0.5f * obs.aperture;
        scan.angle_increment = obs.aperture / static_cast<float>(n - 1);
    } else {
        scan.angle_min = 0.0f;
        scan.angle_increment = obs.aperture > 0.0f ? obs.aperture : 1.0f;
    }
    scan.ranges.resize(n);
    for (std::size_t k = 0; k < n; ++k) scan.ranges[k] = obs.getScanRange(k);
    flagBeams(scan, options);
    // A beam the sensor itself flagged as no return stays invalid.
    for (std::size_t k = 0; k < n; ++k) {
        if (!obs.getScanRangeValidity(k)) scan.valid[k] = 0;
        obs.setScanRangeValidity(k, scan.valid[k] != 0);
    }
    return scan;
}

std::shared_ptr<mrpt::obs::CObservation2DRangeScan> makeObservation(const Scan& scan,
                                                                    const std::string& label) {
    auto obs = std::make_shared<mrpt::obs::CObservation2DRangeScan>();
    const std::size_t n = scan.size();
    obs->sensorLabel = label;
    obs->timestamp = mrpt::Clock::fromDouble(scan.timestamp);
    obs->rightToLeft = true;
    obs->maxRange = scan.max_range;
    obs->aperture = n >= 2 ? static_cast<float>(n - 1) * scan.angle_increment : 0.0f;
    // MRPT centres the fan on the sensor's x axis; fold angle_min into the sensor yaw.
    const double yaw = scan.sensor_pose.theta + scan.angle_min + 0.5 * obs->aperture;
    obs->sensorPose =
        mrpt::poses::CPose3D(scan.sensor_pose.x, scan.sensor_pose.y, 0.0, wrapAngle(yaw), 0.0, 0.0);
    obs->resizeScan(n);
    for (std::size_t k = 0; k < n; ++k) {
        const float r = scan.ranges[k];
        obs->setScanRange(k, std::isfinite(r) ? r : scan.max_range);
        obs->setScanRangeValidity(k, k < scan.valid.size() && scan.valid[k] != 0);
    }
    return obs;
}

ObjectBytes objectBytes(const mrpt::serialization::CSerializable& object) {
    mrpt::io::CMemoryStream buffer;
    auto archive = mrpt::serialization::archiveFrom(buffer);
    archive << object;
    const auto* data = static_cast<const std::uint8_t*>(buffer.getRawBufferData());
    return ObjectBytes(data, data + buffer.getTotalBytesCount());
}

std::shared_ptr<mrpt::obs::CObservation2DRangeScan> observationOf(const Step& step) {
    if (!step.observation) return makeObservation(step.scan, step.sensor_label);
    mrpt::io::CMemoryStream buffer;
    buffer.assignMemoryNotOwn(step.observation->data(), step.observation->size());
    mrpt::serialization::CSerializable::Ptr object;
    try {
        auto archive = mrpt::serialization::archiveFrom(buffer);
        object = archive.ReadObject();
    } catch (const std::exception& e) {
        throw RuntimeError("step " + std::to_string(step.index) +
                           ": its observation cannot be read back: " + mrptMessage(e.what()));
    }
    auto scan = std::dynamic_pointer_cast<mrpt::obs::CObservation2DRangeScan>(object);
    if (!scan)
        throw RuntimeError("step " + std::to_string(step.index) +
                           ": its observation is not a CObservation2DRangeScan");
    return scan;
}

}  // namespace rbpf::io
