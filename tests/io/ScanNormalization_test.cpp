#include <rbpf/io/ScanNormalization.h>
#include <rbpf/mrpt/Observations.h>

#include <mrpt/obs/CObservation2DRangeScan.h>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace rbpf::io {
namespace {

mrpt::obs::CObservation2DRangeScan make(bool right_to_left, const std::vector<float>& r,
                                        float aperture) {
    mrpt::obs::CObservation2DRangeScan s;
    s.rightToLeft = right_to_left;
    s.aperture = aperture;
    s.maxRange = 5.0f;
    s.resizeScan(r.size());
    for (std::size_t k = 0; k < r.size(); ++k) {
        s.setScanRange(k, r[k]);
        s.setScanRangeValidity(k, true);
    }
    return s;
}

TEST(ScanNormalization, ReversesClockwiseScansKeepingWorldDirections) {
    auto obs = make(false, {1, 2, 3, 4}, static_cast<float>(M_PI / 2));
    std::vector<float> before_angle;
    for (std::size_t k = 0; k < 4; ++k) before_angle.push_back(obs.getScanAngle(k));
    const Scan s = normalizeObservation(obs, {});
    EXPECT_TRUE(obs.rightToLeft);
    EXPECT_EQ(s.ranges, (std::vector<float>{4, 3, 2, 1}));
    EXPECT_GT(s.angle_increment, 0.0f);
    // Range 1 was at the original beam 0's angle; it is now at beam 3.
    EXPECT_NEAR(s.angle(3), before_angle[0], 1e-6);
    EXPECT_NEAR(obs.getScanAngle(3), before_angle[0], 1e-6);
    EXPECT_FLOAT_EQ(obs.getScanRange(3), 1.0f);
}

TEST(ScanNormalization, FlagsNanInfNegativeShortAndMaxRangeBeams) {
    const float nan = std::numeric_limits<float>::quiet_NaN();
    const float inf = std::numeric_limits<float>::infinity();
    auto obs = make(true, {1.0f, nan, inf, -2.0f, 0.001f, 5.0f, 7.0f, 4.99f}, 1.0f);
    obs.setScanRangeValidity(7, false);  // the sensor's own "no return" flag is kept
    SourceOptions o;
    o.min_range = 0.01;
    o.max_usable_range = 3.0;
    const Scan s = normalizeObservation(obs, o);
    EXPECT_EQ(s.valid, (std::vector<unsigned char>{1, 0, 0, 0, 0, 0, 0, 0}));
    EXPECT_FLOAT_EQ(s.max_range, 5.0f);
    EXPECT_FLOAT_EQ(s.max_usable_range, 3.0f);
    for (std::size_t k = 0; k < s.size(); ++k)
        EXPECT_EQ(obs.getScanRangeValidity(k), s.valid[k] != 0) << k;
}

TEST(ScanNormalization, KeepsFullCircleScans) {
    auto obs = make(true, std::vector<float>(360, 2.0f), static_cast<float>(2 * M_PI));
    const Scan s = normalizeObservation(obs, {});
    ASSERT_EQ(s.size(), 360u);
    EXPECT_NEAR(s.angle(359) - s.angle(0), 2 * M_PI, 1e-5);
}

TEST(ScanNormalization, MakeObservationMatchesScanAngles) {
    Scan s;
    s.angle_min = static_cast<float>(-M_PI / 2);
    s.angle_increment = static_cast<float>(M_PI / 180);
    s.max_range = 20;
    s.sensor_pose = {0.3, 0.1, 0.2};
    s.ranges.assign(180, 1.0f);
    s.ranges[5] = std::numeric_limits<float>::quiet_NaN();
    flagBeams(s, {});
    const auto obs = makeObservation(s, "L");
    ASSERT_EQ(obs->getScanSize(), 180u);
    for (std::size_t k = 0; k < 180; ++k)
        EXPECT_NEAR(wrapAngle(obs->sensorPose.yaw() + obs->getScanAngle(k) -
                              (s.sensor_pose.theta + s.angle(k))),
                    0.0, 1e-5)
            << k;
    EXPECT_FALSE(obs->getScanRangeValidity(5));
    EXPECT_FLOAT_EQ(obs->getScanRange(5), 20.0f);
    EXPECT_NEAR(obs->sensorPose.x(), 0.3, 1e-12);
}

}  // namespace
}  // namespace rbpf::io
