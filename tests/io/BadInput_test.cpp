#include "TestFiles.h"

#include <rbpf/core/Errors.h>
#include <rbpf/io/ScanNormalization.h>
#include <rbpf/io/Source.h>
#include <rbpf/mrpt/RawlogWriter.h>

#include <mrpt/io/CFileOutputStream.h>
#include <mrpt/obs/CObservationOdometry.h>
#include <mrpt/serialization/CArchive.h>

#include <random>

namespace rbpf::io {
namespace {

// Opens and drains `path`; returns the IoError message ("" when none was thrown).
std::string ioErrorOf(const std::string& path, std::size_t* steps_read = nullptr) {
    std::size_t n = 0;
    try {
        auto src = openSource(path);
        while (src->next()) ++n;
    } catch (const IoError& e) {
        if (steps_read) *steps_read = n;
        return e.what();
    }
    if (steps_read) *steps_read = n;
    return {};
}

void expectMentions(const std::string& message, const std::string& what) {
    EXPECT_NE(message.find(what), std::string::npos)
        << "message: '" << message << "'\nexpected to mention: '" << what << "'";
}

std::string carmenLog(int lines) {
    std::string s;
    for (int i = 0; i < lines; ++i) {
        const std::string t = std::to_string(i);
        s += "ODOM " + t + " 0 0 0 0 0 " + t + " h " + t + "\n";
        s += "FLASER 3 1 2 3 0 0 0 0 0 0 " + t + " h " + t + "\n";
    }
    return s;
}

Step someStep(int i) {
    Step s;
    s.timestamp = 10.0 + i;
    s.has_odometry = true;
    s.odometry = {0.1 * i, 0, 0};
    s.scan.angle_min = -1;
    s.scan.angle_increment = 0.5f;
    s.scan.max_range = 10;
    s.scan.ranges.assign(5, 2.0f);
    flagBeams(s.scan, {});
    return s;
}

TEST(BadInput, MissingFile) {
    const std::string msg = ioErrorOf("/nonexistent/dir/log.clf");
    expectMentions(msg, "/nonexistent/dir/log.clf");
    expectMentions(msg, "no such file");
}

TEST(BadInput, EmptyFile) {
    test::TempDir dir;
    const std::string path = dir.file("empty.rawlog");
    test::writeText(path, "");
    const std::string msg = ioErrorOf(path);
    expectMentions(msg, path);
    expectMentions(msg, "empty");
}

TEST(BadInput, EmptyGzipFile) {
    test::TempDir dir;
    const std::string path = dir.file("empty.clf.gz");
    test::writeGzip(path, "");
    const std::string msg = ioErrorOf(path);
    expectMentions(msg, path);
    expectMentions(msg, "empty");
}

TEST(BadInput, TruncatedGzipCarmen) {
    test::TempDir dir;
    const std::string full = dir.file("full.clf.gz");
    test::writeGzip(full, carmenLog(3000));
    const std::string bytes = test::readFile(full);
    const std::string path = dir.file("cut.clf.gz");
    test::writeText(path, bytes.substr(0, bytes.size() / 2));
    const std::string msg = ioErrorOf(path);
    expectMentions(msg, path);
    expectMentions(msg, "truncated");
}

TEST(BadInput, TruncatedGzipRawlog) {
    test::TempDir dir;
    const std::string full = dir.file("full.rawlog.gz");
    {
        RawlogWriter w(full, RawlogLayout::SensoryFrames);
        for (int i = 0; i < 200; ++i) w.write(someStep(i));
    }
    const std::string bytes = test::readFile(full);
    const std::string path = dir.file("cut.rawlog.gz");
    test::writeText(path, bytes.substr(0, bytes.size() * 2 / 3));
    std::size_t n = 0;
    const std::string msg = ioErrorOf(path, &n);
    expectMentions(msg, path);
    expectMentions(msg, "truncated");
    EXPECT_GT(n, 0u);
    EXPECT_LT(n, 200u);
}

TEST(BadInput, TruncatedPlainRawlogMidRecord) {
    test::TempDir dir;
    const std::string full = dir.file("full.rawlog");
    {
        RawlogWriter w(full, RawlogLayout::Observations);
        for (int i = 0; i < 20; ++i) w.write(someStep(i));
    }
    const std::string bytes = test::readFile(full);
    const std::string path = dir.file("cut.rawlog");
    test::writeText(path, bytes.substr(0, bytes.size() - 7));
    const std::string msg = ioErrorOf(path);
    expectMentions(msg, path);
    expectMentions(msg, "record");
    // MRPT's own message, not its "==== MRPT exception ====" banner or its call stack.
    EXPECT_EQ(msg.find("MRPT exception"), std::string::npos) << msg;
    EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
}

TEST(BadInput, RandomBytes) {
    test::TempDir dir;
    std::mt19937 rng(42);
    for (int trial = 0; trial < 20; ++trial) {
        std::string bytes(4096, '\0');
        for (auto& c : bytes) c = static_cast<char>(rng() & 0xff);
        const std::string path = dir.file("random" + std::to_string(trial) + ".rawlog");
        test::writeText(path, bytes);
        const std::string msg = ioErrorOf(path);
        expectMentions(msg, path);
    }
}

TEST(BadInput, RandomBytesAfterAValidRawlogHeader) {
    test::TempDir dir;
    std::mt19937 rng(7);
    for (int trial = 0; trial < 20; ++trial) {
        // A real first record, then garbage: the reader must stop with an error, not crash.
        const std::string good = dir.file("good.rawlog");
        {
            RawlogWriter w(good, RawlogLayout::Observations);
            w.write(someStep(0));
        }
        std::string bytes = test::readFile(good);
        for (int i = 0; i < 2000; ++i) bytes += static_cast<char>(rng() & 0xff);
        const std::string path = dir.file("mixed" + std::to_string(trial) + ".rawlog");
        test::writeText(path, bytes);
        const std::string msg = ioErrorOf(path);
        expectMentions(msg, path);
    }
}

TEST(BadInput, RawlogWithoutLaserScans) {
    test::TempDir dir;
    const std::string path = dir.file("odo.rawlog");
    {
        mrpt::io::CFileOutputStream out(path);
        auto a = mrpt::serialization::archiveFrom(out);
        for (int i = 0; i < 3; ++i) {
            mrpt::obs::CObservationOdometry o;
            o.timestamp = mrpt::Clock::fromDouble(100.0 + i);
            a << o;
        }
    }
    const std::string msg = ioErrorOf(path);
    expectMentions(msg, path);
    expectMentions(msg, "no laser scans");
}

TEST(BadInput, CarmenLogWithoutScans) {
    test::TempDir dir;
    const std::string path = dir.file("odom.log");
    test::writeText(path,
                    "# nothing\nPARAM robot_front_laser_max 80 h 0\nODOM 0 0 0 0 0 0 1 h 1\n");
    const std::string msg = ioErrorOf(path);
    expectMentions(msg, "no laser scans in this CARMEN log");
    EXPECT_EQ(msg.find("unknown log format"), std::string::npos) << msg;
}

TEST(BadInput, TextWithoutACarmenMessageIsOfNoKnownFormat) {
    test::TempDir dir;
    const std::string path = dir.file("hostname");
    test::writeText(path, "build-host\n# a comment\nFLASERS are not lines of a log\n");
    const std::string msg = ioErrorOf(path);
    EXPECT_EQ(msg, path + ": unknown log format: neither CARMEN text nor an MRPT rawlog");
}

TEST(BadInput, CarmenLineWithTooFewFieldsNamesFileAndLine) {
    test::TempDir dir;
    const std::string path = dir.file("short.clf");
    test::writeText(path, carmenLog(2) + "FLASER 180 1 2 3 4\n");
    const std::string msg = ioErrorOf(path);
    expectMentions(msg, path + ":5:");
    expectMentions(msg, "FLASER");
}

TEST(BadInput, CarmenOdomWithTooFewFieldsNamesFileAndLine) {
    test::TempDir dir;
    const std::string path = dir.file("short.log");
    test::writeText(path, "# c\nODOM 1 2\n");
    expectMentions(ioErrorOf(path), path + ":2:");
}

TEST(BadInput, CarmenNonNumberNamesFileLineAndToken) {
    test::TempDir dir;
    const std::string path = dir.file("nonnum.clf.gz");
    test::writeGzip(path, carmenLog(1) + "FLASER 3 1 x2 3 0 0 0 0 0 0 5 h 5\n");
    const std::string msg = ioErrorOf(path);
    expectMentions(msg, path + ":3:");
    expectMentions(msg, "'x2'");
}

TEST(BadInput, CarmenBadBeamCount) {
    test::TempDir dir;
    const std::string path = dir.file("count.clf");
    test::writeText(path, "FLASER -3 1 2 3 0 0 0 0 0 0 5 h 5\n");
    expectMentions(ioErrorOf(path), path + ":1:");
}

TEST(BadInput, NanRangesAreInvalidBeamsNotErrors) {
    test::TempDir dir;
    const std::string path = dir.file("nan.clf");
    test::writeText(path, "FLASER 3 nan inf 2 0 0 0 0 0 0 5 h 5\n");
    auto src = openSource(path);
    const auto s = src->next();
    ASSERT_TRUE(s);
    EXPECT_EQ(s->scan.valid, (std::vector<unsigned char>{0, 0, 1}));
}

TEST(BadInput, CarmenNonFinitePoseIsAnError) {
    test::TempDir dir;
    const std::string path = dir.file("pose.clf");
    test::writeText(path, "ODOM nan 0 0 0 0 0 1 h 1\nFLASER 3 1 2 3 0 0 0 0 0 0 5 h 5\n");
    expectMentions(ioErrorOf(path), path + ":1:");
}

TEST(BadInput, UnwritableOutput) {
    try {
        RawlogWriter w("/nonexistent/dir/out.rawlog", RawlogLayout::SensoryFrames);
        FAIL() << "no error";
    } catch (const IoError& e) {
        expectMentions(e.what(), "/nonexistent/dir/out.rawlog");
    }
}

}  // namespace
}  // namespace rbpf::io
