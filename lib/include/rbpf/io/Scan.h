#pragma once

#include <rbpf/core/Pose2.h>

#include <vector>

namespace rbpf::io {

/// A 2D laser scan normalised for the engines: beams counter-clockwise, angles in the
/// sensor frame, every beam flagged. Sources fill it; engines never see format quirks.
struct Scan {
    double timestamp = 0.0;        ///< seconds
    Pose2 sensor_pose;             ///< sensor on the robot (robot frame)
    float angle_min = 0.0f;        ///< angle of beam 0, radians, sensor frame
    float angle_increment = 0.0f;  ///< radians between beams, > 0 (counter-clockwise)
    float max_range = 0.0f;        ///< the sensor's own maximum range, metres
    /// Valid beams longer than this carry free space only (SourceOptions::max_usable_range,
    /// capped at max_range); metres.
    float max_usable_range = 0.0f;
    std::vector<float> ranges;         ///< metres; meaningful only where valid[k]
    std::vector<unsigned char> valid;  ///< 1: a real return; 0: no return / invalid

    std::size_t size() const { return ranges.size(); }
    /// Whether any beam is a real return (an engine has nothing to weigh or map without one).
    bool hasValidBeam() const {
        for (std::size_t k = 0; k < size() && k < valid.size(); ++k)
            if (valid[k]) return true;
        return false;
    }
    double angle(std::size_t k) const {
        return static_cast<double>(angle_min) + static_cast<double>(k) * angle_increment;
    }
};

}  // namespace rbpf::io
