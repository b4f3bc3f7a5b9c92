#include <rbpf/core/Errors.h>
#include <rbpf/core/Pose2.h>
#include <rbpf/io/MrptObjectBytes.h>

#include <cmath>
#include <cstring>

namespace rbpf::io {

void MrptArchiveWriter::u16(std::uint16_t v) {
    for (int i = 0; i < 2; ++i) u8(static_cast<std::uint8_t>(v >> (8 * i)));
}

void MrptArchiveWriter::u32(std::uint32_t v) {
    for (int i = 0; i < 4; ++i) u8(static_cast<std::uint8_t>(v >> (8 * i)));
}

void MrptArchiveWriter::u64(std::uint64_t v) {
    for (int i = 0; i < 8; ++i) u8(static_cast<std::uint8_t>(v >> (8 * i)));
}

void MrptArchiveWriter::f32(float v) {
    std::uint32_t bits = 0;
    std::memcpy(&bits, &v, sizeof bits);
    u32(bits);
}

void MrptArchiveWriter::f64(double v) {
    std::uint64_t bits = 0;
    std::memcpy(&bits, &v, sizeof bits);
    u64(bits);
}

void MrptArchiveWriter::str(const std::string& s) {
    u32(static_cast<std::uint32_t>(s.size()));
    bytes(s.data(), s.size());
}

void MrptArchiveWriter::floats(const std::vector<float>& v) {
    u32(static_cast<std::uint32_t>(v.size()));
    for (const float f : v) f32(f);
}

void MrptArchiveWriter::bytes(const void* p, std::size_t n) {
    const auto* b = static_cast<const std::uint8_t*>(p);
    out_.insert(out_.end(), b, b + n);
}

void MrptArchiveWriter::beginObject(const std::string& class_name, std::uint8_t version) {
    // MRPT's reader takes at most 120 characters; the length's high bit marks the format MRPT
    // has written since 0.5.5 (before it, a 4-byte length).
    if (class_name.empty() || class_name.size() > 120)
        throw RuntimeError("an MRPT class name of " + std::to_string(class_name.size()) +
                           " characters: \"" + class_name + "\"");
    u8(static_cast<std::uint8_t>(0x80 | class_name.size()));
    bytes(class_name.data(), class_name.size());
    u8(version);
}

namespace {

constexpr double kTwoPi = 2.0 * M_PI;

// mrpt::math::wrapToPi, which CPose3D's constructor applies to its angles: through fmod of
// a + pi, so an angle already in (-pi, pi] can come out a bit off.
double mrptWrapToPi(double a) {
    double b = a + M_PI;
    const bool was_negative = b < 0;
    b = std::fmod(b, kTwoPi);
    if (was_negative) b += kTwoPi;
    return b - M_PI;
}

// x86-64's cvttsd2si: truncation towards zero, 0x8000000000000000 for NaN and out of range.
std::uint64_t truncateToInt64Bits(double x) {
    constexpr double k2Pow63 = 9223372036854775808.0;
    if (!(x >= -k2Pow63 && x < k2Pow63)) return std::uint64_t{1} << 63;
    return static_cast<std::uint64_t>(static_cast<std::int64_t>(x));
}

}  // namespace

std::uint64_t mrptTimestamp(double seconds) {
    // fromDouble is uint64_t(t * 1e7) + the 1601-to-1970 offset. GCC converts a double to
    // uint64_t as the int64 conversion below 2^63 (so a negative time wraps, as wanted) and as
    // the int64 conversion of x - 2^63 with the top bit flipped from there on.
    constexpr std::uint64_t k1601To1970 = UINT64_C(116444736) * UINT64_C(1000000000);
    constexpr double k2Pow63 = 9223372036854775808.0;
    const double ticks = seconds * 10000000.0;
    const std::uint64_t count =
        ticks >= k2Pow63 ? truncateToInt64Bits(ticks - k2Pow63) ^ (std::uint64_t{1} << 63)
                         : truncateToInt64Bits(ticks);
    return count + k1601To1970;
}

void writePose3D(MrptArchiveWriter& out, double x, double y, double yaw) {
    // CPose3D(x, y, 0, yaw, 0, 0) holds its translation and the rotation matrix SO<3>::fromYPR
    // builds from the wrapped angles; version 3 writes those 3 + 9 doubles, row by row.
    const double w_yaw = mrptWrapToPi(yaw), pitch = mrptWrapToPi(0.0), roll = mrptWrapToPi(0.0);
    const double cy = std::cos(w_yaw), sy = std::sin(w_yaw);
    const double cp = std::cos(pitch), sp = std::sin(pitch);
    const double cr = std::cos(roll), sr = std::sin(roll);
    const double rotation[9] = {cy * cp,
                                cy * sp * sr - sy * cr,
                                cy * sp * cr + sy * sr,  //
                                sy * cp,
                                sy * sp * sr + cy * cr,
                                sy * sp * cr - cy * sr,  //
                                -sp,
                                cp * sr,
                                cp * cr};
    out.beginObject("mrpt::poses::CPose3D", 3);
    out.f64(x);
    out.f64(y);
    out.f64(0.0);
    for (const double r : rotation) out.f64(r);
    out.endObject();
}

ObjectBytes scanObjectBytes(const Scan& scan, const std::string& label) {
    // makeObservation's observation, field by field as CObservation2DRangeScan's version 7
    // writes them; the fields it leaves alone keep their defaults (stdError 0.01, beamAperture
    // 0, deltaPitch 0, no intensities).
    const std::size_t n = scan.size();
    const float aperture = n >= 2 ? static_cast<float>(n - 1) * scan.angle_increment : 0.0f;
    const double yaw = scan.sensor_pose.theta + scan.angle_min + 0.5 * aperture;

    ObjectBytes bytes;
    bytes.reserve(160 + 5 * n + label.size());
    MrptArchiveWriter out(bytes);
    out.beginObject("mrpt::obs::CObservation2DRangeScan", 7);
    out.f32(aperture);
    out.boolean(true);  // rightToLeft
    out.f32(scan.max_range);
    writePose3D(out, scan.sensor_pose.x, scan.sensor_pose.y, wrapAngle(yaw));
    out.u32(static_cast<std::uint32_t>(n));
    for (std::size_t k = 0; k < n; ++k) {
        const float r = scan.ranges[k];
        out.f32(std::isfinite(r) ? r : scan.max_range);
    }
    for (std::size_t k = 0; k < n; ++k) out.boolean(k < scan.valid.size() && scan.valid[k] != 0);
    out.f32(0.01f);  // stdError
    out.u64(mrptTimestamp(scan.timestamp));
    out.f32(0.0f);  // beamAperture
    out.str(label);
    out.f64(0.0);        // deltaPitch
    out.boolean(false);  // no intensities
    out.endObject();
    return bytes;
}

ObjectBytes gridObjectBytes(const map::GridCells& grid) {
    const std::size_t cells = std::size_t{grid.size_x} * grid.size_y;
    if (cells == 0) throw RuntimeError("a grid of no cells cannot be written as MRPT's grid");
    if (grid.cells.size() != cells)
        throw RuntimeError("a grid of " + std::to_string(grid.size_x) + " x " +
                           std::to_string(grid.size_y) + " cells holds " +
                           std::to_string(grid.cells.size()));

    ObjectBytes bytes;
    bytes.reserve(cells + 640);
    MrptArchiveWriter out(bytes);
    out.beginObject("mrpt::maps::COccupancyGridMap2D", 6);
    out.u8(8);  // bits per cell
    out.u32(grid.size_x);
    out.u32(grid.size_y);
    out.f32(grid.x_min);
    out.f32(grid.x_max);
    out.f32(grid.y_min);
    out.f32(grid.y_max);
    out.f32(grid.resolution);
    out.bytes(grid.cells.data(), cells);

    // TInsertionOptions' defaults, as COccupancyGridMap2D.h gives them.
    out.f32(0.0f);                                       // mapAltitude
    out.boolean(false);                                  // useMapAltitude
    out.f32(15.0f);                                      // maxDistanceInsertion
    out.f32(0.65f);                                      // maxOccupancyUpdateCertainty
    out.boolean(true);                                   // considerInvalidRangesAsFreeSpace
    out.u16(1);                                          // decimation
    out.f32(0.05f * static_cast<float>(M_PI) / 180.0f);  // horizontalTolerance: DEG2RAD(0.05f)

    // TLikelihoodOptions' defaults.
    out.i32(4);                                       // likelihoodMethod: lmLikelihoodField_Thrun
    out.f32(0.35f);                                   // LF_stdHit
    out.f32(0.95f);                                   // LF_zHit
    out.f32(0.05f);                                   // LF_zRandom
    out.f32(81.0f);                                   // LF_maxRange
    out.u32(5);                                       // LF_decimation
    out.f32(0.3f);                                    // LF_maxCorrsDistance
    out.boolean(false);                               // LF_alternateAverageMethod
    out.f32(2.5f);                                    // MI_exponent
    out.u32(10);                                      // MI_skip_rays
    out.f32(1.5f);                                    // MI_ratio_max_distance
    out.boolean(true);                                // rayTracing_useDistanceFilter
    out.i32(10);                                      // rayTracing_decimation
    out.f32(1.0f);                                    // rayTracing_stdHit
    out.i32(1);                                       // consensus_takeEachRange
    out.f32(5.0f);                                    // consensus_pow
    out.floats(std::vector<float>(100, 1 / 100.0f));  // OWA_weights
    out.boolean(true);                                // enableLikelihoodCache

    // genericMapParams, an object of its own: enableSaveAs3DObject, enableObservationLikelihood,
    // enableObservationInsertion.
    out.beginObject("mrpt::maps::TMapGenericParams", 0);
    out.boolean(true);
    out.boolean(true);
    out.boolean(true);
    out.endObject();

    out.f32(1.0f);       // CFD_features_gaussian_size
    out.f32(3.0f);       // CFD_features_median_size
    out.boolean(false);  // wideningBeamsWithDistance
    out.endObject();
    return bytes;
}

}  // namespace rbpf::io
