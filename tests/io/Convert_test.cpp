#include "RunCommand.h"
#include "TestFiles.h"

#include <rbpf/eval/TrajectoryIO.h>
#include <rbpf/io/LogFormat.h>
#include <rbpf/io/LogSummary.h>
#include <rbpf/io/Source.h>

#include <sys/wait.h>

#include <cmath>
#include <cstdlib>
#include <vector>

namespace rbpf::io {
namespace {

// Runs the rbpf CLI; returns its exit code and fills `out` with stdout+stderr.
int rbpf(const std::string& args, std::string* out) {
    const auto r = rbpf::test::runCommand(rbpf::test::rbpfExe() + " " + args);
    if (out) *out = r.output;
    return r.exit_code;
}

void expectSameSteps(const std::vector<Step>& a, const std::vector<Step>& b) {
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i) {
        SCOPED_TRACE("step " + std::to_string(i));
        ASSERT_NEAR(a[i].timestamp, b[i].timestamp, 1e-6);
        ASSERT_EQ(a[i].has_odometry, b[i].has_odometry);
        ASSERT_NEAR(a[i].odometry.x, b[i].odometry.x, 1e-5);
        ASSERT_NEAR(a[i].odometry.y, b[i].odometry.y, 1e-5);
        ASSERT_NEAR(wrapAngle(a[i].odometry.theta - b[i].odometry.theta), 0.0, 1e-6);
        const Scan& sa = a[i].scan;
        const Scan& sb = b[i].scan;
        ASSERT_EQ(sa.size(), sb.size());
        ASSERT_FLOAT_EQ(sa.max_range, sb.max_range);
        for (std::size_t k = 0; k < sa.size(); ++k) {
            ASSERT_NEAR(wrapAngle(sa.sensor_pose.theta + sa.angle(k) -
                                  (sb.sensor_pose.theta + sb.angle(k))),
                        0.0, 1e-5)
                << "beam " << k;
            ASSERT_EQ(sa.valid[k], sb.valid[k]) << "beam " << k;
            ASSERT_FLOAT_EQ(sa.ranges[k], sb.ranges[k]) << "beam " << k;
        }
    }
}

TEST(Convert, CarmenToSensoryFramesToObservationsKeepsScansAndOdometry) {
    test::TempDir dir;
    const std::string in = rbpf::test::radish("aces.clf.gz");
    const std::string sf = dir.file("aces-sf.rawlog.gz");
    const std::string obs = dir.file("aces-obs.rawlog");
    std::string out;
    ASSERT_EQ(rbpf("convert '" + in + "' '" + sf + "'", &out), 0) << out;
    EXPECT_NE(out.find("converted 440 scans"), std::string::npos) << out;
    EXPECT_EQ(detectLogFormat(sf), LogFormat::RawlogSensoryFrames);
    ASSERT_EQ(rbpf("convert '" + sf + "' '" + obs + "'", &out), 0) << out;
    EXPECT_EQ(detectLogFormat(obs), LogFormat::RawlogObservations);
    const auto original = test::readSteps(in);
    expectSameSteps(original, test::readSteps(sf));
    expectSameSteps(original, test::readSteps(obs));
}

// infinite-corridor's clock starts at -0.446 s: MRPT's own Clock::toDouble would read those
// first scans back at about 1.8e12 s.
LARGE_LOG_TEST(Convert, TimesBefore1970SurviveARawlog) {
    test::TempDir dir;
    const std::string in = test::datasets() + "/radish/infinite-corridor.clf.gz";
    const std::string obs = dir.file("corridor-obs.rawlog");
    std::string out;
    ASSERT_EQ(rbpf("convert '" + in + "' '" + obs + "' --format obs", &out), 0) << out;
    const auto original = test::readSteps(in);
    ASSERT_LT(original.front().timestamp, 0.0);
    expectSameSteps(original, test::readSteps(obs));
}

// The scans unchanged and each one's odometry its pose in the reference: paired by time on
// intel, by scan order on freiburg-campus (every scan stamped 0).
LARGE_LOG_TEST(Convert, OdometryFromAReferenceIsThatReference) {
    test::TempDir dir;
    for (const std::string name : {"intel", "freiburg-campus"}) {
        SCOPED_TRACE(name);
        const std::string in = test::datasets() + "/radish/" + name + ".clf.gz";
        const std::string ref = test::datasets() + "/radish/" + name + ".ref.txt";
        const std::string exact = dir.file(name + "-exact.rawlog");
        std::string out;
        ASSERT_EQ(rbpf("convert '" + in + "' '" + exact + "' --odometry-from '" + ref + "'", &out),
                  0)
            << out;
        EXPECT_NE(out.find(", odometry from " + ref), std::string::npos) << out;
        const auto original = test::readSteps(in);
        auto expected = original;
        const auto poses = eval::readTrajectory(ref);
        ASSERT_EQ(poses.size(), expected.size());
        for (std::size_t i = 0; i < expected.size(); ++i) {
            ASSERT_NEAR(poses[i].t, expected[i].timestamp, 1e-3);
            expected[i].odometry = poses[i].pose;
        }
        const auto converted = test::readSteps(exact);
        expectSameSteps(expected, converted);
        // The log's own odometry differs, so the test sees the replacement.
        EXPECT_GT(std::hypot(original.back().odometry.x - converted.back().odometry.x,
                             original.back().odometry.y - converted.back().odometry.y),
                  0.5);
    }
}

TEST(Convert, AReferenceWithoutAScansPoseIsAnError) {
    test::TempDir dir;
    const std::string in = dir.file("tiny.log");
    test::writeText(in, "FLASER 3 1 2 3 0 0 0 1 0 0 5 h 5\nFLASER 3 1 2 3 0 0 0 2 0 0 6 h 6\n");
    const std::string ref = dir.file("ref.txt");
    test::writeText(ref, "5 1 2 0.5\n5.5 1 2 0.5\n");
    const std::string exact = dir.file("exact.rawlog");
    std::string out;
    EXPECT_EQ(rbpf("convert '" + in + "' '" + exact + "' --odometry-from '" + ref + "'", &out), 2)
        << out;
    EXPECT_NE(out.find(ref + ": no pose for scan 2 (t = 6 s) within 0.001 s"), std::string::npos)
        << out;
    EXPECT_FALSE(std::filesystem::exists(exact));
    // A wider tolerance finds 5.5 s for the scan at 6 s.
    ASSERT_EQ(
        rbpf("convert '" + in + "' '" + exact + "' --odometry-from '" + ref + "' --tolerance 0.6",
             &out),
        0)
        << out;
    EXPECT_EQ(test::readSteps(exact).size(), 2u);
    EXPECT_EQ(rbpf("convert '" + in + "' '" + exact + "' --tolerance 1", &out), 1) << out;
    EXPECT_NE(out.find("--tolerance: only with --odometry-from"), std::string::npos) << out;
    test::writeText(ref, "5 1 2\n");
    EXPECT_EQ(rbpf("convert '" + in + "' '" + exact + "' --odometry-from '" + ref + "'", &out), 2)
        << out;
    EXPECT_NE(out.find(ref + ":1"), std::string::npos) << out;
}

TEST(Convert, ExplicitFormatAndErrorsGiveTheDocumentedExitCodes) {
    test::TempDir dir;
    const std::string in = dir.file("tiny.log");
    test::writeText(in, "FLASER 3 1 2 3 0 0 0 1 0 0 5 h 5\nFLASER 3 1 2 3 0 0 0 2 0 0 6 h 6\n");
    const std::string out_obs = dir.file("tiny.rawlog");
    std::string out;
    ASSERT_EQ(rbpf("convert '" + in + "' '" + out_obs + "' --format obs", &out), 0) << out;
    EXPECT_EQ(detectLogFormat(out_obs), LogFormat::RawlogObservations);
    EXPECT_EQ(test::readSteps(out_obs).size(), 2u);
    EXPECT_EQ(rbpf("convert '" + in + "' x.rawlog --format xml", &out), 1) << out;
    EXPECT_NE(out.find("--format"), std::string::npos) << out;
    EXPECT_EQ(rbpf("convert only-one-arg", &out), 1) << out;
    EXPECT_EQ(rbpf("convert /nonexistent.clf '" + dir.file("o.rawlog") + "'", &out), 2) << out;
    EXPECT_NE(out.find("/nonexistent.clf"), std::string::npos) << out;
    // A failed conversion leaves no half-written output behind.
    const std::string bad = dir.file("bad.log");
    test::writeText(bad, "FLASER 3 1 2 3 0 0 0 1 0 0 5 h 5\nFLASER 3 1 2\n");
    const std::string partial = dir.file("partial.rawlog");
    EXPECT_EQ(rbpf("convert '" + bad + "' '" + partial + "'", &out), 2) << out;
    EXPECT_NE(out.find(bad + ":2:"), std::string::npos) << out;
    EXPECT_FALSE(std::filesystem::exists(partial));
}

TEST(LogSummary, DescribesAces) {
    const LogSummary s = summarizeLog(rbpf::test::radish("aces.clf.gz"));
    EXPECT_EQ(s.format, LogFormat::Carmen);
    EXPECT_EQ(s.scans, 440u);
    EXPECT_EQ(s.odometry_records, 440u);
    ASSERT_EQ(s.sensors.size(), 1u);
    EXPECT_EQ(s.sensors[0].label, "FLASER");
    EXPECT_EQ(s.sensors[0].beam_counts, (std::vector<std::size_t>{180}));
    EXPECT_NEAR(s.sensors[0].aperture, 179.0 * M_PI / 180.0, 1e-5);
    EXPECT_NEAR(s.sensors[0].angle_min, -M_PI / 2, 1e-5);
    EXPECT_NEAR(s.first_time, 21.0199, 1e-9);
    EXPECT_GT(s.duration, 0.0);
    EXPECT_NEAR(s.scan_rate, 439.0 / s.duration, 1e-9);
    EXPECT_GT(s.odometry_path_length, 10.0);
    EXPECT_EQ(s.beams, 440u * 180u);
    EXPECT_GE(s.invalid_fraction, 0.0);
    EXPECT_LT(s.invalid_fraction, 0.5);
    EXPECT_EQ(s.time_repeats, 0u);
    EXPECT_EQ(s.time_steps_back, 0u);
}

// Logs whose scans share timestamps, and one whose timestamps step back, say so.
LARGE_LOG_TEST(LogSummary, CountsScanTimesThatRepeatOrStepBack) {
    const LogSummary campus = summarizeLog(test::datasets() + "/radish/freiburg-campus.clf.gz");
    EXPECT_EQ(campus.scans, 2008u);
    EXPECT_EQ(campus.time_repeats, 2007u);
    EXPECT_EQ(campus.time_steps_back, 0u);
    const LogSummary intel = summarizeLog(test::datasets() + "/radish/intel.clf.gz");
    EXPECT_EQ(intel.time_repeats, 0u);
    EXPECT_EQ(intel.time_steps_back, 4u);
    EXPECT_NE(formatText(intel).find("timestamps:        0 scans repeat the previous scan's, 4 "
                                     "step back"),
              std::string::npos)
        << formatText(intel);
    EXPECT_NE(formatJson(campus).find("\"time_repeats\": 2007,"), std::string::npos);
}

TEST(LogSummary, InfoCommandPrintsTextAndJson) {
    test::TempDir dir;
    const std::string in = rbpf::test::radish("aces.clf.gz");
    std::string out;
    ASSERT_EQ(rbpf("info '" + in + "'", &out), 0) << out;
    EXPECT_NE(out.find("scans:             440"), std::string::npos) << out;
    EXPECT_NE(out.find("timestamps:        increasing"), std::string::npos) << out;
    ASSERT_EQ(rbpf("info '" + in + "' --json", &out), 0) << out;
    EXPECT_NE(out.find("\"scans\": 440,"), std::string::npos) << out;
    EXPECT_NE(out.find("\"format\": \"carmen\""), std::string::npos) << out;
    EXPECT_NE(out.find("\"beam_counts\": [180]"), std::string::npos) << out;
    EXPECT_EQ(rbpf("info", &out), 1) << out;
    EXPECT_EQ(rbpf("info /nonexistent.rawlog", &out), 2) << out;
}

}  // namespace
}  // namespace rbpf::io
