#include "TestFiles.h"

#include <rbpf/core/Errors.h>
#include <rbpf/io/CarmenLayout.h>
#include <rbpf/io/Source.h>
#include <rbpf/mrpt/Observations.h>

#include <mrpt/obs/CObservation2DRangeScan.h>

#include <cmath>
#include <vector>

namespace rbpf::io {
namespace {

constexpr double kDeg = M_PI / 180.0;

// Every Step of `path`; the source says it read the whole file.
std::vector<Step> readAll(const std::string& path, const SourceOptions& o = {}) {
    auto src = openSource(path, o);
    std::vector<Step> steps;
    while (auto s = src->next()) steps.push_back(std::move(*s));
    EXPECT_DOUBLE_EQ(src->progress(), 1.0);
    return steps;
}

// Two ODOM records bracketing a 4-beam FLASER; beams: valid, NaN, at max, negative.
const char* kTinyLog =
    "# a tiny CARMEN log\n"
    "PARAM robot_front_laser_max 10.0 nohost 0\n"
    "PARAM robot_frontlaser_offset 0.2 nohost 0\n"
    "PARAM robot_use_laser on nohost 0\n"
    "ODOM 0 0 0 0 0 0 1.0 nohost 1.0\n"
    "SONAR 1 2 3 nohost 1.2\n"
    "FLASER 4 1.5 nan 10.0 -1 9 9 9 7 7 7 1.5 nohost 1.5\n"
    "ODOM 2 4 1.0 0 0 0 2.0 nohost 2.0\n"
    "\n"
    "FLASER 4 0.005 2 3 4 9 9 9 7 7 7 3.0 nohost 3.0\n";

void checkTiny(const std::vector<Step>& steps) {
    ASSERT_EQ(steps.size(), 2u);
    const Step& a = steps[0];
    EXPECT_EQ(a.index, 0u);
    EXPECT_DOUBLE_EQ(a.timestamp, 1.5);
    ASSERT_TRUE(a.has_odometry);
    // ODOM lines win over the FLASER's own fields; halfway between t=1 and t=2.
    EXPECT_NEAR(a.odometry.x, 1.0, 1e-12);
    EXPECT_NEAR(a.odometry.y, 2.0, 1e-12);
    EXPECT_NEAR(a.odometry.theta, 0.5, 1e-12);
    EXPECT_FLOAT_EQ(a.scan.max_range, 10.0f);
    EXPECT_FLOAT_EQ(a.scan.max_usable_range, 10.0f);  // no cap by default: the sensor max
    EXPECT_DOUBLE_EQ(a.scan.sensor_pose.x, 0.2);
    ASSERT_EQ(a.scan.size(), 4u);
    EXPECT_NEAR(a.scan.angle_min, -90 * kDeg, 1e-6);
    EXPECT_NEAR(a.scan.angle_increment, 45 * kDeg, 1e-6);
    EXPECT_EQ(std::vector<unsigned char>(a.scan.valid), (std::vector<unsigned char>{1, 0, 0, 0}));
    EXPECT_FLOAT_EQ(a.scan.ranges[0], 1.5f);
    // After the last ODOM: the last record.
    const Step& b = steps[1];
    EXPECT_EQ(b.index, 1u);
    EXPECT_NEAR(b.odometry.x, 2.0, 1e-12);
    EXPECT_NEAR(b.odometry.theta, 1.0, 1e-12);
    EXPECT_EQ(std::vector<unsigned char>(b.scan.valid), (std::vector<unsigned char>{0, 1, 1, 1}));
    // The MRPT observation (the step's bytes, read back by MRPT) points its beams the same way
    // as the Scan.
    ASSERT_TRUE(a.observation);
    const auto obs = observationOf(a);
    ASSERT_EQ(obs->getScanSize(), 4u);
    for (std::size_t k = 0; k < 4; ++k) {
        const double obs_angle = obs->sensorPose.yaw() + obs->getScanAngle(k);
        EXPECT_NEAR(wrapAngle(obs_angle - (a.scan.sensor_pose.theta + a.scan.angle(k))), 0.0, 1e-6)
            << "beam " << k;
        EXPECT_EQ(obs->getScanRangeValidity(k), a.scan.valid[k] != 0);
    }
    EXPECT_EQ(obs->sensorLabel, "FLASER");
    EXPECT_EQ(a.sensor_label, "FLASER");
}

TEST(CarmenLayout, EvenCountsStartAtMinus90WithSpacing180OverN) {
    for (std::size_t n : {180u, 360u, 4u}) {
        const BeamLayout l = carmenBeamLayout(n);
        EXPECT_NEAR(l.angle_min, -90 * kDeg, 1e-12) << n;
        EXPECT_NEAR(l.angle_increment, 180.0 / n * kDeg, 1e-12) << n;
        EXPECT_NEAR(l.angle_min + (n - 1) * l.angle_increment, (90 - 180.0 / n) * kDeg, 1e-9);
    }
}

TEST(CarmenLayout, OddCountsSpanMinus90ToPlus90Inclusive) {
    for (std::size_t n : {181u, 361u, 5u}) {
        const BeamLayout l = carmenBeamLayout(n);
        EXPECT_NEAR(l.angle_min, -90 * kDeg, 1e-12) << n;
        EXPECT_NEAR(l.angle_min + (n - 1) * l.angle_increment, 90 * kDeg, 1e-9) << n;
    }
}

TEST(CarmenSource, ReadsPlainTinyLog) {
    test::TempDir dir;
    const std::string path = dir.file("tiny.log");
    test::writeText(path, kTinyLog);
    checkTiny(readAll(path));
}

TEST(CarmenSource, ReadsGzipTinyLog) {
    test::TempDir dir;
    const std::string path = dir.file("tiny.clf.gz");
    test::writeGzip(path, kTinyLog);
    checkTiny(readAll(path));
}

TEST(CarmenSource, UsesLaserOdometryFieldsWithoutOdomLines) {
    test::TempDir dir;
    const std::string path = dir.file("noodom.clf");
    test::writeText(path,
                    "FLASER 3 1 2 3 0 0 0 1 2 0.5 10.0 host 10.0\n"
                    "FLASER 3 1 2 3 0 0 0 3 4 0.7 11.0 host 11.0\n");
    const auto steps = readAll(path);
    ASSERT_EQ(steps.size(), 2u);
    EXPECT_TRUE(steps[0].has_odometry);
    EXPECT_DOUBLE_EQ(steps[0].odometry.x, 1.0);
    EXPECT_DOUBLE_EQ(steps[0].odometry.y, 2.0);
    EXPECT_DOUBLE_EQ(steps[1].odometry.theta, 0.7);
    // Odd count: -90..+90 inclusive; no PARAM: the default maximum range.
    EXPECT_NEAR(steps[0].scan.angle_increment, 90 * kDeg, 1e-6);
    EXPECT_FLOAT_EQ(steps[0].scan.max_range, static_cast<float>(kCarmenDefaultMaxRange));
}

// freiburg-campus stamps every line 0: ODOM cannot be placed in time, so each scan takes its
// laser line's own odometry fields (a time lookup would give every scan the same record).
TEST(CarmenSource, OdomLinesWithRepeatedTimesGiveWayToTheLaserLinesOdometry) {
    test::TempDir dir;
    const std::string path = dir.file("sametime.clf");
    test::writeText(path,
                    "ODOM 0 0 0 0 0 0 0 nohost 0\n"
                    "FLASER 3 1 2 3 0 0 0 0 0 0 0 nohost 0\n"
                    "ODOM 1 0 0.1 0 0 0 0 nohost 0\n"
                    "FLASER 3 1 2 3 1 0 0.1 1 0 0.1 0 nohost 0\n"
                    "ODOM 2 0.5 0.3 0 0 0 0 nohost 0\n"
                    "FLASER 3 1 2 3 2 0.5 0.3 2 0.5 0.3 0 nohost 0\n");
    const auto steps = readAll(path);
    ASSERT_EQ(steps.size(), 3u);
    for (std::size_t i = 0; i < steps.size(); ++i) ASSERT_TRUE(steps[i].has_odometry) << i;
    EXPECT_DOUBLE_EQ(steps[0].odometry.x, 0.0);
    EXPECT_DOUBLE_EQ(steps[1].odometry.x, 1.0);
    EXPECT_DOUBLE_EQ(steps[1].odometry.theta, 0.1);
    EXPECT_DOUBLE_EQ(steps[2].odometry.x, 2.0);
    EXPECT_DOUBLE_EQ(steps[2].odometry.y, 0.5);
    EXPECT_DOUBLE_EQ(steps[2].odometry.theta, 0.3);
    // A bad ODOM line is still an error naming its line, though its record is not used.
    test::writeText(path,
                    "ODOM 0 0 0 0 0 0 0 nohost 0\n"
                    "FLASER 3 1 2 3 0 0 0 0 0 0 0 nohost 0\n"
                    "ODOM 1 x 0.1 0 0 0 0 nohost 0\n");
    try {
        readAll(path);
        ADD_FAILURE() << "no error for the bad ODOM line";
    } catch (const IoError& e) {
        EXPECT_NE(std::string(e.what()).find(":3"), std::string::npos) << e.what();
    }
}

TEST(CarmenSource, ReadsRobotLaserAndRearLaser) {
    test::TempDir dir;
    const std::string path = dir.file("robot.log");
    // ROBOTLASER1 type start fov res max acc rem n r.. m  laser pose, robot pose, 5 more, ts
    test::writeText(path,
                    "PARAM robot_rearlaser_offset -0.3 nohost 0\n"
                    "ROBOTLASER1 0 -1.0 2.0 0.5 20 0.01 0 5 1 2 3 4 25 0 "
                    "1.1 2.0 0.0 1.0 2.0 0.0 0 0 0 0 0 5.0 host 5.0\n"
                    "RLASER 2 1 2 0 0 0 1.0 2.0 0.0 5.5 host 5.5\n");
    const auto steps = readAll(path);
    ASSERT_EQ(steps.size(), 2u);
    const Scan& s = steps[0].scan;
    EXPECT_FLOAT_EQ(s.angle_min, -1.0f);
    EXPECT_FLOAT_EQ(s.angle_increment, 0.5f);
    EXPECT_FLOAT_EQ(s.max_range, 20.0f);
    EXPECT_NEAR(s.sensor_pose.x, 0.1, 1e-9);  // laser pose minus robot pose
    EXPECT_EQ(std::vector<unsigned char>(s.valid), (std::vector<unsigned char>{1, 1, 1, 1, 0}));
    EXPECT_DOUBLE_EQ(steps[0].odometry.x, 1.0);
    const Scan& r = steps[1].scan;
    EXPECT_DOUBLE_EQ(r.sensor_pose.x, -0.3);
    EXPECT_NEAR(std::abs(r.sensor_pose.theta), M_PI, 1e-12);  // the rear laser looks back
}

TEST(CarmenSource, AcesDatasetHas440IncreasingScansOf180Beams) {
    const auto steps = readAll(rbpf::test::radish("aces.clf.gz"));
    ASSERT_EQ(steps.size(), 440u);
    for (std::size_t i = 0; i < steps.size(); ++i) {
        ASSERT_EQ(steps[i].index, i);
        ASSERT_EQ(steps[i].scan.size(), 180u) << "scan " << i;
        ASSERT_TRUE(steps[i].has_odometry);
        if (i) {
            ASSERT_GT(steps[i].timestamp, steps[i - 1].timestamp) << "scan " << i;
        }
    }
    EXPECT_DOUBLE_EQ(steps[0].timestamp, 21.0199);
    // 5th ODOM line: "ODOM -0.279782 -1.148336 -1.671877 ... 25.409900", same time as scan 4.
    EXPECT_NEAR(steps[4].odometry.x, -0.279782, 1e-9);
    EXPECT_NEAR(steps[4].odometry.y, -1.148336, 1e-9);
    EXPECT_NEAR(steps[4].odometry.theta, -1.671877, 1e-9);
    // 50 m readings are below the default max (no PARAM): valid; the engine caps their use.
    EXPECT_FLOAT_EQ(steps[0].scan.max_usable_range, 81.92f);
}

}  // namespace
}  // namespace rbpf::io
