#include "TestFiles.h"

#include <rbpf/core/Errors.h>
#include <rbpf/io/LogFormat.h>
#include <rbpf/io/ScanNormalization.h>
#include <rbpf/io/Source.h>
#include <rbpf/mrpt/Observations.h>
#include <rbpf/mrpt/RawlogWriter.h>

#include <mrpt/io/CFileGZInputStream.h>
#include <mrpt/io/CFileGZOutputStream.h>
#include <mrpt/io/CFileOutputStream.h>
#include <mrpt/obs/CActionCollection.h>
#include <mrpt/obs/CActionRobotMovement2D.h>
#include <mrpt/obs/CActionRobotMovement3D.h>
#include <mrpt/obs/CObservation2DRangeScan.h>
#include <mrpt/obs/CObservationOdometry.h>
#include <mrpt/obs/CRawlog.h>
#include <mrpt/obs/CSensoryFrame.h>
#include <mrpt/poses/CPosePDFGaussian.h>
#include <mrpt/serialization/CArchive.h>

#include <cmath>
#include <cstdint>
#include <fstream>
#include <iterator>
#include <limits>
#include <string>
#include <vector>

namespace rbpf::io {
namespace {

// A clockwise (rightToLeft=false) 5-beam scan with one NaN and one reading at maxRange.
mrpt::obs::CObservation2DRangeScan::Ptr clockwiseScan(double t) {
    auto s = std::make_shared<mrpt::obs::CObservation2DRangeScan>();
    s->sensorLabel = "LIDAR";
    s->timestamp = mrpt::Clock::fromDouble(t);
    s->rightToLeft = false;
    s->aperture = static_cast<float>(M_PI);
    s->maxRange = 8.0f;
    s->sensorPose = mrpt::poses::CPose3D(0.1, 0, 0, 0, 0, 0);
    const std::vector<float> r = {1, 2, std::numeric_limits<float>::quiet_NaN(), 4, 8};
    s->resizeScan(r.size());
    for (std::size_t k = 0; k < r.size(); ++k) {
        s->setScanRange(k, r[k]);
        s->setScanRangeValidity(k, true);
    }
    return s;
}

mrpt::obs::CObservationOdometry odometry(double t, double x, double y, double phi) {
    mrpt::obs::CObservationOdometry o;
    o.timestamp = mrpt::Clock::fromDouble(t);
    o.odometry = mrpt::poses::CPose2D(x, y, phi);
    return o;
}

template <class Stream>
void writeObservationsLog(Stream& out) {
    auto a = mrpt::serialization::archiveFrom(out);
    a << odometry(1000.0, 0, 0, 0);
    a << *clockwiseScan(1000.25);
    a << odometry(1001.0, 4, -2, 1.0);
    a << *clockwiseScan(1001.5);  // after the last record
}

void checkObservationsLog(const std::string& path) {
    EXPECT_EQ(detectLogFormat(path), LogFormat::RawlogObservations);
    const auto steps = test::readSteps(path);
    ASSERT_EQ(steps.size(), 2u);
    const Step& s = steps[0];
    EXPECT_NEAR(s.timestamp, 1000.25, 1e-6);
    ASSERT_TRUE(s.has_odometry);
    EXPECT_NEAR(s.odometry.x, 1.0, 1e-6);
    EXPECT_NEAR(s.odometry.y, -0.5, 1e-6);
    EXPECT_NEAR(s.odometry.theta, 0.25, 1e-6);
    // Reversed into counter-clockwise order; NaN and the max-range reading are invalid.
    EXPECT_EQ(s.scan.ranges.front(), 8.0f);
    EXPECT_EQ(s.scan.ranges.back(), 1.0f);
    EXPECT_EQ(std::vector<unsigned char>(s.scan.valid),
              (std::vector<unsigned char>{0, 1, 0, 1, 1}));
    EXPECT_NEAR(s.scan.angle_min, -M_PI / 2, 1e-6);
    EXPECT_NEAR(s.scan.angle_increment, M_PI / 4, 1e-6);
    EXPECT_FLOAT_EQ(s.scan.max_range, 8.0f);
    EXPECT_DOUBLE_EQ(s.scan.sensor_pose.x, 0.1);
    ASSERT_TRUE(s.observation);
    const auto obs = observationOf(s);
    EXPECT_TRUE(obs->rightToLeft);
    EXPECT_FALSE(obs->getScanRangeValidity(2));
    EXPECT_NEAR(steps[1].odometry.x, 4.0, 1e-9);
    EXPECT_EQ(steps[1].index, 1u);
}

TEST(RawlogSource, ReadsObservationsOnlyPlain) {
    test::TempDir dir;
    const std::string path = dir.file("obs.rawlog");
    {
        mrpt::io::CFileOutputStream out(path);
        writeObservationsLog(out);
    }
    checkObservationsLog(path);
}

TEST(RawlogSource, ReadsObservationsOnlyGzip) {
    test::TempDir dir;
    const std::string path = dir.file("obs.rawlog");
    {
        mrpt::io::CFileGZOutputStream out(path);
        writeObservationsLog(out);
    }
    ASSERT_EQ(static_cast<unsigned char>(test::readFile(path)[0]), 0x1f);
    checkObservationsLog(path);
}

mrpt::obs::CActionCollection moveBy(double x, double y, double phi, double t) {
    mrpt::obs::CActionRobotMovement2D move;
    move.computeFromOdometry(mrpt::poses::CPose2D(x, y, phi), {});
    move.timestamp = t < 0 ? INVALID_TIMESTAMP : mrpt::Clock::fromDouble(t);
    mrpt::obs::CActionCollection acts;
    acts.insert(move);
    return acts;
}

mrpt::obs::CSensoryFrame frame(double t) {
    mrpt::obs::CSensoryFrame sf;
    sf.insert(clockwiseScan(t));
    return sf;
}

template <class Stream>
void writeSensoryFramesLog(Stream& out) {
    auto a = mrpt::serialization::archiveFrom(out);
    a << frame(50.0);                       // before any action: the origin
    a << moveBy(1.0, 0.0, M_PI / 2, 51.0);  // timed action
    a << frame(51.0);
    a << moveBy(2.0, 0.0, 0.0, -1);  // untimed: takes the next scan's time
    a << frame(52.0);
}

void checkSensoryFramesLog(const std::string& path) {
    EXPECT_EQ(detectLogFormat(path), LogFormat::RawlogSensoryFrames);
    const auto steps = test::readSteps(path);
    ASSERT_EQ(steps.size(), 3u);
    EXPECT_NEAR(steps[0].odometry.x, 0.0, 1e-9);
    EXPECT_NEAR(steps[1].odometry.x, 1.0, 1e-6);
    EXPECT_NEAR(steps[1].odometry.theta, M_PI / 2, 1e-6);
    // Increment (2,0,0) in the robot frame after turning left: +2 in y.
    EXPECT_NEAR(steps[2].odometry.x, 1.0, 1e-6);
    EXPECT_NEAR(steps[2].odometry.y, 2.0, 1e-6);
    EXPECT_NEAR(steps[2].timestamp, 52.0, 1e-6);
    EXPECT_EQ(std::vector<unsigned char>(steps[2].scan.valid),
              (std::vector<unsigned char>{0, 1, 0, 1, 1}));
}

TEST(RawlogSource, ReadsSensoryFramesPlain) {
    test::TempDir dir;
    const std::string path = dir.file("sf.rawlog");
    {
        mrpt::io::CFileOutputStream out(path);
        writeSensoryFramesLog(out);
    }
    checkSensoryFramesLog(path);
}

TEST(RawlogSource, ReadsSensoryFramesGzip) {
    test::TempDir dir;
    const std::string path = dir.file("sf.rawlog.gz");
    {
        mrpt::io::CFileGZOutputStream out(path);
        writeSensoryFramesLog(out);
    }
    checkSensoryFramesLog(path);
}

std::vector<Step> syntheticSteps() {
    std::vector<Step> steps;
    for (int i = 0; i < 6; ++i) {
        Step s;
        s.index = static_cast<std::size_t>(i);
        s.timestamp = 200.0 + 0.5 * i;  // at most 2.1 m/s: plausible motion
        s.has_odometry = true;
        s.odometry = {3.0 + 0.5 * i, -1.0 + 0.1 * i * i, wrapAngle(2.5 + 0.4 * i)};
        s.scan.timestamp = s.timestamp;
        s.scan.angle_min = -1.0f;
        s.scan.angle_increment = 0.25f;
        s.scan.max_range = 12.0f;
        s.scan.ranges = {1.0f + i, 2.0f, 12.0f, 3.5f, 0.0f, 4.0f, 5.0f, 6.0f, 7.0f};
        flagBeams(s.scan, {});
        steps.push_back(s);
    }
    return steps;
}

void expectSame(const std::vector<Step>& a, const std::vector<Step>& b) {
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i) {
        SCOPED_TRACE("step " + std::to_string(i));
        EXPECT_EQ(b[i].index, i);
        EXPECT_NEAR(a[i].timestamp, b[i].timestamp, 1e-6);
        EXPECT_EQ(a[i].has_odometry, b[i].has_odometry);
        EXPECT_NEAR(a[i].odometry.x, b[i].odometry.x, 1e-6);
        EXPECT_NEAR(a[i].odometry.y, b[i].odometry.y, 1e-6);
        EXPECT_NEAR(wrapAngle(a[i].odometry.theta - b[i].odometry.theta), 0.0, 1e-6);
        const Scan& sa = a[i].scan;
        const Scan& sb = b[i].scan;
        ASSERT_EQ(sa.size(), sb.size());
        EXPECT_FLOAT_EQ(sa.max_range, sb.max_range);
        EXPECT_NEAR(sa.sensor_pose.x, sb.sensor_pose.x, 1e-6);
        for (std::size_t k = 0; k < sa.size(); ++k) {
            EXPECT_NEAR(wrapAngle(sa.sensor_pose.theta + sa.angle(k) -
                                  (sb.sensor_pose.theta + sb.angle(k))),
                        0.0, 1e-5)
                << "beam " << k;
            EXPECT_EQ(sa.valid[k], sb.valid[k]) << "beam " << k;
            if (sa.valid[k]) {
                EXPECT_FLOAT_EQ(sa.ranges[k], sb.ranges[k]) << "beam " << k;
            }
        }
    }
}

class WriterRoundTrip : public ::testing::TestWithParam<std::tuple<RawlogLayout, const char*>> {};

TEST_P(WriterRoundTrip, ReadsBackTheSameSteps) {
    const auto [layout, name] = GetParam();
    test::TempDir dir;
    const std::string path = dir.file(name);
    const auto steps = syntheticSteps();
    {
        RawlogWriter w(path, layout);
        for (const auto& s : steps) w.write(s);
        EXPECT_EQ(w.stepsWritten(), steps.size());
    }
    EXPECT_EQ(detectLogFormat(path), layout == RawlogLayout::Observations
                                         ? LogFormat::RawlogObservations
                                         : LogFormat::RawlogSensoryFrames);
    expectSame(steps, test::readSteps(path));
}

INSTANTIATE_TEST_SUITE_P(
    Layouts, WriterRoundTrip,
    ::testing::Values(std::make_tuple(RawlogLayout::Observations, "w.rawlog"),
                      std::make_tuple(RawlogLayout::Observations, "w.rawlog.gz"),
                      std::make_tuple(RawlogLayout::SensoryFrames, "w.rawlog"),
                      std::make_tuple(RawlogLayout::SensoryFrames, "w.rawlog.gz")));

TEST(RawlogWriter, SensoryFrameOutputReadsWithMrptsOwnActionObservationReader) {
    test::TempDir dir;
    const std::string path = dir.file("mrpt.rawlog.gz");
    const auto steps = syntheticSteps();
    {
        RawlogWriter w(path, RawlogLayout::SensoryFrames);
        for (const auto& s : steps) w.write(s);
    }
    // The way rbpf-slam reads a rawlog: action / sensory-frame pairs through MRPT's streams.
    mrpt::io::CFileGZInputStream in(path);
    auto archive = mrpt::serialization::archiveFrom(in);
    mrpt::obs::CActionCollection::Ptr acts;
    mrpt::obs::CSensoryFrame::Ptr sf;
    std::size_t entry = 0, pairs = 0;
    Pose2 odometry;
    while (mrpt::obs::CRawlog::readActionObservationPair(archive, acts, sf, entry)) {
        ASSERT_TRUE(acts && sf);
        const auto move = acts->getBestMovementEstimation();
        ASSERT_TRUE(move);
        const auto inc = move->poseChange->getMeanVal();
        odometry = odometry.oplus({inc.x(), inc.y(), inc.phi()});
        const auto scan = sf->getObservationByClass<mrpt::obs::CObservation2DRangeScan>();
        ASSERT_TRUE(scan);
        EXPECT_EQ(scan->getScanSize(), steps[pairs].scan.size());
        EXPECT_NEAR(odometry.x, steps[pairs].odometry.x, 1e-6) << "pair " << pairs;
        EXPECT_NEAR(odometry.y, steps[pairs].odometry.y, 1e-6) << "pair " << pairs;
        ++pairs;
    }
    EXPECT_EQ(pairs, steps.size());
}

TEST(RawlogWriter, FlushesEveryStepSoAnUnclosedFileIsReadable) {
    test::TempDir dir;
    const std::string path = dir.file("live.rawlog.gz");
    const auto steps = syntheticSteps();
    RawlogWriter w(path, RawlogLayout::SensoryFrames);
    for (int i = 0; i < 3; ++i) w.write(steps[i]);
    // Not closed: what was flushed so far must read back (a gzip stream without trailer).
    auto src = openSource(path);
    int n = 0;
    try {
        while (src->next()) ++n;
    } catch (const IoError& e) {
        EXPECT_NE(std::string(e.what()).find("truncated"), std::string::npos) << e.what();
    }
    EXPECT_EQ(n, 3);
}

TEST(RawlogSource, ReadsMrptSampleSensoryFrameLog) {
    const std::string path =
        "/usr/share/mrpt/datasets/2006-01ENE-21-SENA_Telecom Faculty_one_loop_only.rawlog";
    EXPECT_EQ(detectLogFormat(path), LogFormat::RawlogSensoryFrames);
    const auto steps = test::readSteps(path);
    // The sample holds 225 sensory frames with one 361-beam SICK scan each, 224 actions.
    ASSERT_EQ(steps.size(), 225u);
    double path_length = 0;
    for (std::size_t i = 0; i < steps.size(); ++i) {
        ASSERT_TRUE(steps[i].has_odometry);
        ASSERT_EQ(steps[i].scan.size(), 361u);
        if (i) {
            ASSERT_GE(steps[i].timestamp, steps[i - 1].timestamp) << "scan " << i;
            path_length += std::hypot(steps[i].odometry.x - steps[i - 1].odometry.x,
                                      steps[i].odometry.y - steps[i - 1].odometry.y);
        }
    }
    EXPECT_NEAR(path_length, 76.3, 1.0);  // one loop of the building
}

// Corrupt records found by the rawlog fuzz target (docs/RELIABILITY.md), each made here from a
// valid log with one field changed.

std::string readBytes(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

void writeBytes(const std::string& path, const std::string& bytes) {
    std::ofstream(path, std::ios::binary) << bytes;
}

std::string ioErrorOf(const std::string& path) {
    try {
        test::readSteps(path);
    } catch (const IoError& e) {
        return e.what();
    }
    return "";
}

// MRPT allocates a string at the length the file gives before reading it: a length of 2 GB
// in a 300-byte file is refused before any memory is taken, naming the record.
TEST(RawlogSource, ALengthLargerThanTheFileCouldHoldIsAnErrorNamingTheRecord) {
    test::TempDir dir;
    const std::string path = dir.file("long-label.rawlog");
    {
        mrpt::io::CFileOutputStream out(path);
        writeObservationsLog(out);
    }
    std::string bytes = readBytes(path);
    const std::string label = std::string("\x05\0\0\0", 4) + "LIDAR";
    const std::size_t at = bytes.find(label);
    ASSERT_NE(at, std::string::npos);
    bytes.replace(at, 4, std::string("\xf0\xff\xff\x7f", 4));  // 2^31 - 16
    writeBytes(path, bytes);
    const std::string error = ioErrorOf(path);
#ifdef __SANITIZE_ADDRESS__
    // AddressSanitizer's operator new comes before rbpf-core's bound (core/AllocationLimit.h):
    // MRPT then allocates the string and fails reading it.
    EXPECT_NE(error.find(path + ": record 2: "), std::string::npos) << error;
#else
    EXPECT_EQ(error,
              path + ": record 2: corrupt: it gives a length larger than the file could hold");
#endif
}

// An odometry action estimated otherwise than by odometry carries its pose change as an
// object, which MRPT 2.5.8 copies without checking what it read: anything but a pose PDF
// crashed it. Refused instead, naming the record and what was there.
TEST(RawlogSource, AnOdometryActionWhosePoseChangeIsNoPosePdfIsAnErrorNamingTheRecord) {
    test::TempDir dir;
    const std::string path = dir.file("action.rawlog");
    {
        mrpt::obs::CActionRobotMovement2D move;
        move.estimationMethod = mrpt::obs::CActionRobotMovement2D::emScan2DMatching;
        move.poseChange = std::make_shared<mrpt::poses::CPosePDFGaussian>();
        move.timestamp = mrpt::Clock::fromDouble(51.0);
        mrpt::obs::CActionCollection acts;
        acts.insert(move);
        mrpt::io::CFileOutputStream out(path);
        auto a = mrpt::serialization::archiveFrom(out);
        a << frame(50.0) << acts << frame(51.0);
    }
    EXPECT_EQ(ioErrorOf(path), "");  // as written: read
    std::string bytes = readBytes(path);
    const std::string pdf = "mrpt::poses::CPosePDFGaussian";
    const std::size_t at = bytes.find(pdf);
    ASSERT_NE(at, std::string::npos);
    bytes.replace(at, pdf.size(), "mrpt::poses::CPose2DInterpSeq");  // same length, not a PDF
    writeBytes(path, bytes);
    EXPECT_EQ(ioErrorOf(path),
              path +
                  ": record 2: corrupt odometry action (mrpt::obs::CActionRobotMovement2D "
                  "version 7): its pose change is a mrpt::poses::CPose2DInterpSeq, not a pose "
                  "PDF");
}

// A scan's beam geometry from a corrupt record: an aperture that is no angle, a sensor pose
// that is not finite. Each would make every beam angle infinite.
TEST(RawlogSource, AScanWhoseGeometryIsNotFiniteIsAnErrorNamingTheRecord) {
    test::TempDir dir;
    const std::string path = dir.file("geometry.rawlog");
    for (const bool bad_pose : {false, true}) {
        {
            mrpt::io::CFileOutputStream out(path);
            auto a = mrpt::serialization::archiveFrom(out);
            a << odometry(1000.0, 0, 0, 0);
            auto scan = clockwiseScan(1000.25);
            if (bad_pose)
                scan->sensorPose = mrpt::poses::CPose3D(std::nan(""), 0, 0, 0, 0, 0);
            else
                scan->aperture = std::numeric_limits<float>::infinity();
            a << *scan;
        }
        const std::string error = ioErrorOf(path);
        EXPECT_EQ(error.rfind(path + ": record 2: ", 0), 0u) << error;
        EXPECT_NE(error.find(bad_pose ? "sensor pose" : "aperture"), std::string::npos) << error;
    }
}

// A container's header and element count written by hand (MRPT's own writers cannot put a
// non-action in an action collection, nor write an old frame version): 0x80 | name length, the
// name, the version byte, then what `fields` writes; the elements and the end flag follow.
void writeHeader(mrpt::serialization::CArchive& a, const std::string& name, std::uint8_t version) {
    a << static_cast<std::uint8_t>(0x80 | name.size());
    a.WriteBuffer(name.data(), name.size());
    a << version;
}

void writeNullObject(mrpt::serialization::CArchive& a) {
    a.WriteObject(static_cast<const mrpt::serialization::CSerializable*>(nullptr));
}

constexpr std::uint8_t kEndFlag = 0x88;  // MRPT's end of every object

// MRPT 2.5.8 reads an element of an action collection that is not an action (an observation, a
// null object) and then copies it through the empty pointer its cast gave: a crash. The guard
// checks the first element from the bytes; a later one is refused as MRPT reads its header,
// naming the record. An action of another kind before the odometry is read past.
TEST(RawlogSource, AnActionCollectionElementThatIsNoActionIsRefusedNamingTheRecord) {
    test::TempDir dir;
    const std::string path = dir.file("mixed-actions.rawlog");
    enum class Second { Move3d, Null, Observation };
    for (const Second second : {Second::Move3d, Second::Null, Second::Observation}) {
        {
            mrpt::io::CFileOutputStream out(path);
            auto a = mrpt::serialization::archiveFrom(out);
            a << frame(50.0);
            writeHeader(a, "mrpt::obs::CActionCollection", 0);
            a << std::uint32_t{3};
            const mrpt::obs::CActionRobotMovement3D move3d;
            a.WriteObject(&move3d);
            const mrpt::obs::CObservationOdometry odo = odometry(50.5, 7.0, 7.0, 0.0);
            if (second == Second::Move3d) a.WriteObject(&move3d);
            if (second == Second::Null) writeNullObject(a);
            if (second == Second::Observation) a.WriteObject(&odo);
            const auto acts = moveBy(1.0, 0.0, M_PI / 2, 51.0);
            a.WriteObject(&acts.get(0));
            a << kEndFlag;
            a << frame(51.0);
        }
        if (second == Second::Move3d) {
            const auto steps = test::readSteps(path);
            ASSERT_EQ(steps.size(), 2u);
            EXPECT_NEAR(steps[1].odometry.x, 1.0, 1e-6);
            EXPECT_NEAR(steps[1].odometry.theta, M_PI / 2, 1e-6);
            continue;
        }
        EXPECT_EQ(ioErrorOf(path),
                  path + ": record 2: corrupt: " +
                      (second == Second::Null ? "a null object" : "a CObservationOdometry") +
                      " as an element of a CActionCollection, which holds actions only");
    }
}

// CSensoryFrame version 0 sets the frame's time into every element MRPT read, an empty pointer
// too; only the first element can be checked before MRPT reads on, so such a frame of more than
// one observation is refused, naming the record. One of one observation is read.
TEST(RawlogSource, AVersion0SensoryFrameOfSeveralObservationsIsRefusedNamingTheRecord) {
    test::TempDir dir;
    const std::string path = dir.file("old-frame.rawlog");
    for (const std::uint32_t count : {1u, 2u}) {
        {
            mrpt::io::CFileOutputStream out(path);
            auto a = mrpt::serialization::archiveFrom(out);
            a << frame(50.0);
            writeHeader(a, "mrpt::obs::CSensoryFrame", 0);
            a << std::uint32_t{0};  // the ID of versions 0 and 1
            // Version 0's time stamp, which MRPT gives every element.
            const auto stamp = static_cast<std::uint64_t>(
                mrpt::Clock::fromDouble(51.0).time_since_epoch().count());
            a << stamp;
            a << count;
            a.WriteObject(clockwiseScan(51.0).get());
            if (count == 2) writeNullObject(a);
            a << kEndFlag;
        }
        if (count == 1) {
            EXPECT_EQ(test::readSteps(path).size(), 2u);
            continue;
        }
        EXPECT_EQ(ioErrorOf(path), path +
                                       ": record 2: a CSensoryFrame of serialization version 0 "
                                       "holding 2 observations: MRPT 2.5.8 reads them unchecked, "
                                       "so only frames of one are read in that version");
    }
}

}  // namespace
}  // namespace rbpf::io
