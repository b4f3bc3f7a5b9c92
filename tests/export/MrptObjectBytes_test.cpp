// The bytes written without MRPT (rbpf/io/MrptObjectBytes.h, rbpf/export/MrptMapFiles.h) are
// the bytes MRPT's own CArchive writes for the same objects, and MRPT reads the files back.
#include "ReadFile.h"
#include "TempDir.h"

#include <rbpf/core/Errors.h>
#include <rbpf/export/MrptMapFiles.h>
#include <rbpf/io/MrptObjectBytes.h>
#include <rbpf/mrpt/Observations.h>

#include <mrpt/core/Clock.h>
#include <mrpt/io/CFileGZInputStream.h>
#include <mrpt/io/CFileGZOutputStream.h>
#include <mrpt/maps/COccupancyGridMap2D.h>
#include <mrpt/maps/CSimpleMap.h>
#include <mrpt/obs/CObservation2DRangeScan.h>
#include <mrpt/obs/CSensoryFrame.h>
#include <mrpt/poses/CPose3DPDFGaussian.h>
#include <mrpt/serialization/CArchive.h>

#include <gtest/gtest.h>
#include <zlib.h>

#include <array>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <limits>
#include <random>

using namespace rbpf;
using rbpf::io::ObjectBytes;
using rbpf::test::TempDir;

namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
constexpr float kInf = std::numeric_limits<float>::infinity();

// "" when the two are equal, else their sizes and the first byte where they part.
std::string difference(const ObjectBytes& ours, const ObjectBytes& mrpt) {
    if (ours == mrpt) return "";
    const std::size_t n = std::min(ours.size(), mrpt.size());
    std::size_t at = 0;
    while (at < n && ours[at] == mrpt[at]) ++at;
    std::string text = "ours " + std::to_string(ours.size()) + " bytes, MRPT's " +
                       std::to_string(mrpt.size()) + "; first difference at byte " +
                       std::to_string(at);
    if (at < n) text += ": " + std::to_string(ours[at]) + " instead of " + std::to_string(mrpt[at]);
    return text;
}

// The decompressed content of a gzip file.
ObjectBytes gunzip(const std::string& path) {
    gzFile gz = gzopen(path.c_str(), "rb");
    if (!gz) throw std::runtime_error(path + ": cannot open");
    ObjectBytes out;
    std::uint8_t buffer[1 << 16];
    int n = 0;
    while ((n = gzread(gz, buffer, sizeof buffer)) > 0) out.insert(out.end(), buffer, buffer + n);
    gzclose(gz);
    if (n < 0) throw std::runtime_error(path + ": corrupt");
    return out;
}

// Whether the file starts as gzip does (1f 8b), as MRPT's .gridmap and .simplemap files do.
bool isGzip(const std::string& path) {
    const std::string head = rbpf::test::readFile(path).substr(0, 2);
    return head == "\x1f\x8b";
}

// A scan of `n` beams with ranges 0.5 + 0.01 k, all valid.
io::Scan scanOf(std::size_t n, double t, Pose2 sensor, float angle_min, float increment,
                float max_range = 30.0f) {
    io::Scan s;
    s.timestamp = t;
    s.sensor_pose = sensor;
    s.angle_min = angle_min;
    s.angle_increment = increment;
    s.max_range = max_range;
    s.max_usable_range = max_range;
    for (std::size_t k = 0; k < n; ++k) s.ranges.push_back(0.5f + 0.01f * static_cast<float>(k));
    s.valid.assign(n, 1);
    return s;
}

struct LabelledScan {
    io::Scan scan;
    std::string label;
};

// Beam counts 0, 1, 2, 181, 1081; invalid beams; NaN and infinite ranges; sensor poses and
// first angles off zero; labels with spaces, quotes, tabs, UTF-8; times before 1970, fractional,
// large, past MRPT's 64-bit range, NaN.
std::vector<LabelledScan> scans() {
    std::vector<LabelledScan> out;
    out.push_back({scanOf(0, 0.0, {}, 0.0f, 0.0f), ""});
    out.push_back({scanOf(1, -0.446, {0.2, -0.1, 0.3}, 0.25f, 0.01f), "LASER"});
    out.push_back({scanOf(2, 1234567890.123456, {-1.5, 2.0, -3.0}, -0.5f, 0.75f), "FRONT"});
    {
        auto s = scanOf(181, -1e9, {0.1, 0.0, 0.0}, -static_cast<float>(M_PI_2),
                        static_cast<float>(M_PI / 180.0), 80.0f);
        for (std::size_t k = 0; k < s.size(); k += 7) s.valid[k] = 0;
        s.ranges[3] = kNaN;
        s.ranges[10] = kInf;
        s.ranges[11] = -kInf;
        s.ranges[12] = 80.0f;
        s.ranges[13] = -1.0f;
        s.ranges[14] = 0.0f;
        s.valid[3] = s.valid[10] = s.valid[11] = s.valid[12] = 0;
        out.push_back({s, "laser 2: \"front\"\t\xc3\xbc"});
    }
    {
        auto s = scanOf(1081, 1.7e9 + 1e-7, {0.3, -0.05, 3.1}, -2.35619449f, 0.004363323f);
        for (std::size_t k = 500; k < 600; ++k) s.valid[k] = 0;
        out.push_back({s, "LMS1xx"});
    }
    {
        // valid shorter than ranges: the beams past it are invalid.
        auto s = scanOf(5, 12.5, {0.0, 0.0, 3.14159}, 3.0f, 0.2f);
        s.valid.resize(2);
        out.push_back({s, "short"});
    }
    out.push_back({scanOf(3, -1234.0000001, {}, -3.2f, 0.1f, kInf), "inf max range"});
    out.push_back({scanOf(3, 9.5e11, {}, 0.0f, 0.1f), "past 2^63 ticks"});
    out.push_back({scanOf(3, 2e12, {}, 0.0f, 0.1f), "past 2^64 ticks"});
    out.push_back({scanOf(3, -2e12, {}, 0.0f, 0.1f), "before -2^63 ticks"});
    out.push_back({scanOf(3, std::nan(""), {}, 0.0f, 0.1f), "NaN time"});
    out.push_back({scanOf(4, 1e-8, {1e6, -1e6, -M_PI}, static_cast<float>(M_PI), 0.5f), "pi"});
    return out;
}

// A grid of `grid`'s geometry and cells built and filled through MRPT, default options.
mrpt::maps::COccupancyGridMap2D mrptGrid(const map::GridCells& grid) {
    mrpt::maps::COccupancyGridMap2D g;
    g.setSize(grid.x_min, grid.x_max, grid.y_min, grid.y_max, grid.resolution, 0.5f);
    if (g.getSizeX() != grid.size_x || g.getSizeY() != grid.size_y)
        throw std::runtime_error("MRPT sizes the grid differently");
    for (std::uint32_t y = 0; y < grid.size_y; ++y)
        std::copy(grid.row(y), grid.row(y) + grid.size_x, g.getRow(static_cast<int>(y)));
    return g;
}

// unknownGrid's box with its cells cycling through every value -128 .. 127 from `first`.
map::GridCells filledGrid(float x_min, float x_max, float y_min, float y_max, float resolution,
                          int first = 0) {
    auto g = map::unknownGrid(x_min, x_max, y_min, y_max, resolution);
    for (std::size_t i = 0; i < g.cells.size(); ++i)
        g.cells[i] = static_cast<map::GridCells::Cell>((static_cast<int>(i) + first) % 256 - 128);
    return g;
}

std::vector<map::GridCells> grids() {
    return {
        filledGrid(0.0f, 0.5f, 0.0f, 0.5f, 0.5f),             // 1 x 1
        filledGrid(12.34f, 15.67f, -8.91f, -8.4f, 0.1f, 7),   // 33 x 5, nowhere near the origin
        filledGrid(-1.25f, 1.25f, -0.75f, 0.25f, 0.5f),       // bounds half a cell off: ties
        filledGrid(-20.0f, 20.0f, -3.0f, 12.0f, 0.05f, 200),  // 800 x 300
        filledGrid(-7.3f, 9.1f, 100.2f, 101.0f, 0.3f),
    };
}

std::uint32_t bitsOf(float v) {
    std::uint32_t bits = 0;
    std::memcpy(&bits, &v, sizeof bits);
    return bits;
}

void expectSameScan(const mrpt::obs::CObservation2DRangeScan& got,
                    const mrpt::obs::CObservation2DRangeScan& want, const std::string& what) {
    ASSERT_EQ(got.getScanSize(), want.getScanSize()) << what;
    for (std::size_t k = 0; k < want.getScanSize(); ++k) {
        // Bit for bit: NaN ranges included.
        EXPECT_EQ(bitsOf(got.getScanRange(k)), bitsOf(want.getScanRange(k))) << what << " " << k;
        EXPECT_EQ(got.getScanRangeValidity(k), want.getScanRangeValidity(k)) << what << " " << k;
    }
    EXPECT_EQ(got.aperture, want.aperture) << what;
    EXPECT_EQ(got.rightToLeft, want.rightToLeft) << what;
    EXPECT_EQ(got.maxRange, want.maxRange) << what;
    EXPECT_EQ(got.sensorPose.asTPose(), want.sensorPose.asTPose()) << what;
    EXPECT_EQ(got.sensorLabel, want.sensorLabel) << what;
    EXPECT_EQ(got.timestamp, want.timestamp) << what;
    EXPECT_FALSE(got.hasIntensity()) << what;
}

}  // namespace

TEST(MrptObjectBytes, TimestampsAreMrptsClockFromDouble) {
    constexpr double kInfinity = std::numeric_limits<double>::infinity();
    std::vector<double> times = {0.0, -0.0, 1e-7, 0.446, -0.446, 1234567890.123456, 1.7e9 + 1e-7};
    // Before 1970 and before 1601.
    times.insert(times.end(), {-1e9, -11644473600.0, -11644473600.5});
    // Past 2^63 and 2^64 ticks, either way, infinite and NaN.
    times.insert(times.end(), {9.2e11, 9.5e11, 1.8e12, 2e12, -2e12, 1e300, -1e300});
    times.insert(times.end(), {kInfinity, -kInfinity, std::nan("")});
    for (const double t : times)
        EXPECT_EQ(io::mrptTimestamp(t),
                  static_cast<std::uint64_t>(mrpt::Clock::fromDouble(t).time_since_epoch().count()))
            << t;
}

TEST(MrptObjectBytes, TheScanIsTheBytesMrptWritesForItsObservation) {
    for (const auto& [scan, label] : scans())
        EXPECT_EQ(difference(io::scanObjectBytes(scan, label),
                             io::objectBytes(*io::makeObservation(scan, label))),
                  "")
            << scan.size() << " beams at t = " << scan.timestamp << ", label \"" << label << "\"";
}

TEST(MrptObjectBytes, TheScanIsMrptsBytesForAnySensorPoseAndTime) {
    // CPose3D's rotation goes through MRPT's own angle wrapping and sin/cos: every yaw, including
    // those wrapped from far outside (-pi, pi], gives MRPT's bits.
    std::mt19937 rng(20250611);
    std::uniform_real_distribution<double> angle(-20.0, 20.0), metres(-100.0, 100.0),
        seconds(-2e10, 2e10);
    std::uniform_real_distribution<float> first(-3.5f, 3.5f), step(0.0f, 0.1f);
    int differ = 0;
    for (int i = 0; i < 3000; ++i) {
        const auto scan = scanOf(static_cast<std::size_t>(i % 6), seconds(rng),
                                 {metres(rng), metres(rng), angle(rng)}, first(rng), step(rng));
        const std::string d = difference(io::scanObjectBytes(scan, "L"),
                                         io::objectBytes(*io::makeObservation(scan, "L")));
        if (!d.empty() && ++differ <= 5)
            ADD_FAILURE() << d << " (theta " << scan.sensor_pose.theta << ", angle_min "
                          << scan.angle_min << ", t " << scan.timestamp << ")";
    }
    EXPECT_EQ(differ, 0);
}

TEST(MrptObjectBytes, AGridsBoundsAreTheOnesMrptsSetSizeGives) {
    // setSize rounds the bounds to whole cells with ties to the even cell (mrpt::round).
    for (const auto& box :
         std::vector<std::array<float, 5>>{{-1.25f, 1.25f, -0.75f, 0.25f, 0.5f},
                                           {-0.15f, 0.25f, 0.05f, 0.35f, 0.1f},
                                           {2.5f, 7.5f, -7.5f, -2.5f, 1.0f},
                                           {12.34f, 15.67f, -8.91f, -8.4f, 0.1f}}) {
        const auto ours = map::unknownGrid(box[0], box[1], box[2], box[3], box[4]);
        mrpt::maps::COccupancyGridMap2D g;
        g.setSize(box[0], box[1], box[2], box[3], box[4], 0.5f);
        EXPECT_EQ(ours.size_x, g.getSizeX()) << box[0];
        EXPECT_EQ(ours.size_y, g.getSizeY()) << box[0];
        EXPECT_EQ(ours.x_min, g.getXMin()) << box[0];
        EXPECT_EQ(ours.x_max, g.getXMax()) << box[0];
        EXPECT_EQ(ours.y_min, g.getYMin()) << box[0];
        EXPECT_EQ(ours.y_max, g.getYMax()) << box[0];
        EXPECT_EQ(ours.cells, g.getRawMap()) << box[0];
    }
}

TEST(MrptObjectBytes, TheGridIsTheBytesMrptWritesForItsMap) {
    for (const auto& grid : grids())
        EXPECT_EQ(difference(io::gridObjectBytes(grid), io::objectBytes(mrptGrid(grid))), "")
            << grid.size_x << " x " << grid.size_y << " at (" << grid.x_min << ", " << grid.y_min
            << ")";
}

TEST(MrptObjectBytes, AGridOfNoCellsOrTheWrongNumberIsARuntimeError) {
    map::GridCells empty;
    EXPECT_THROW(io::gridObjectBytes(empty), RuntimeError);
    auto short_grid = filledGrid(0.0f, 1.0f, 0.0f, 1.0f, 0.25f);
    short_grid.cells.pop_back();
    EXPECT_THROW(io::gridObjectBytes(short_grid), RuntimeError);
}

TEST(MrptObjectBytes, MrptReadsTheGridmapBackAsItWouldHaveWrittenIt) {
    TempDir dir;
    for (const auto& grid : grids()) {
        const std::string ours = dir.file("ours.gridmap"), theirs = dir.file("mrpt.gridmap");
        exporter::writeGridmap(grid, ours);
        EXPECT_TRUE(isGzip(ours));
        {
            const auto g = mrptGrid(grid);
            mrpt::io::CFileGZOutputStream out(theirs);
            auto write = mrpt::serialization::archiveFrom(out);
            write << g;
        }
        // Checked first: MRPT's reader can take a wrong file's bytes as a size to allocate.
        ASSERT_EQ(difference(gunzip(ours), gunzip(theirs)), "") << grid.size_x;

        mrpt::io::CFileGZInputStream in(ours);
        mrpt::serialization::CSerializable::Ptr object;
        auto archive = mrpt::serialization::archiveFrom(in);
        archive >> object;
        const auto read = std::dynamic_pointer_cast<mrpt::maps::COccupancyGridMap2D>(object);
        ASSERT_TRUE(read) << "the file does not hold a COccupancyGridMap2D";
        EXPECT_EQ(read->getSizeX(), grid.size_x);
        EXPECT_EQ(read->getSizeY(), grid.size_y);
        EXPECT_EQ(read->getXMin(), grid.x_min);
        EXPECT_EQ(read->getXMax(), grid.x_max);
        EXPECT_EQ(read->getYMin(), grid.y_min);
        EXPECT_EQ(read->getYMax(), grid.y_max);
        EXPECT_EQ(read->getResolution(), grid.resolution);
        EXPECT_EQ(read->getRawMap(), grid.cells);
    }
}

TEST(MrptObjectBytes, MrptReadsTheSimplemapBackAsItWouldHaveWrittenIt) {
    // Poses with angles in and out of (-pi, pi]; scans of ours, of MRPT's own bytes (what a
    // rawlog holds) and missing ones, which are left out.
    const auto all = scans();
    std::vector<TimedPose> path;
    std::vector<std::shared_ptr<const ObjectBytes>> bytes;
    std::vector<std::shared_ptr<mrpt::obs::CObservation2DRangeScan>> observations;
    for (std::size_t i = 0; i < all.size(); ++i) {
        const double theta = -7.0 + 1.3 * static_cast<double>(i);
        path.push_back({static_cast<double>(i), {0.5 * i - 2.0, 1.0 / (i + 1.0), theta}});
        auto obs = io::makeObservation(all[i].scan, all[i].label);
        if (i % 4 == 3) {
            bytes.push_back(nullptr);
            observations.push_back(nullptr);
            continue;
        }
        bytes.push_back(std::make_shared<const ObjectBytes>(
            i % 2 ? io::objectBytes(*obs) : io::scanObjectBytes(all[i].scan, all[i].label)));
        observations.push_back(obs);
    }
    TempDir dir;
    const std::string ours = dir.file("ours.simplemap"), theirs = dir.file("mrpt.simplemap");
    exporter::writeSimplemap(path, bytes, ours);
    EXPECT_TRUE(isGzip(ours));

    mrpt::maps::CSimpleMap expected;
    for (std::size_t i = 0; i < path.size(); ++i) {
        if (!observations[i]) continue;
        const Pose2& p = path[i].pose;
        auto frame = std::make_shared<mrpt::obs::CSensoryFrame>();
        frame->insert(observations[i]);
        expected.insert(std::make_shared<mrpt::poses::CPose3DPDFGaussian>(
                            mrpt::poses::CPose3D(p.x, p.y, 0.0, p.theta, 0.0, 0.0)),
                        frame);
    }
    ASSERT_TRUE(expected.saveToFile(theirs));
    // Checked first: MRPT's reader can take a wrong file's bytes as a size to allocate.
    ASSERT_EQ(difference(gunzip(ours), gunzip(theirs)), "");

    mrpt::maps::CSimpleMap read;
    ASSERT_TRUE(read.loadFromFile(ours));
    ASSERT_EQ(read.size(), expected.size());
    for (std::size_t i = 0; i < read.size(); ++i) {
        const auto [pose, frame] = read.get(i);
        const auto [want_pose, want_frame] = expected.get(i);
        ASSERT_TRUE(pose && frame) << i;
        EXPECT_EQ(pose->getMeanVal().asTPose(), want_pose->getMeanVal().asTPose()) << i;
        mrpt::math::CMatrixDouble66 cov;
        mrpt::poses::CPose3D mean;
        pose->getCovarianceAndMean(cov, mean);
        EXPECT_EQ(cov, mrpt::math::CMatrixDouble66()) << i;
        ASSERT_EQ(frame->size(), 1u) << i;
        const auto scan = frame->getObservationByClass<mrpt::obs::CObservation2DRangeScan>();
        const auto want = want_frame->getObservationByClass<mrpt::obs::CObservation2DRangeScan>();
        ASSERT_TRUE(scan && want) << i;
        expectSameScan(*scan, *want, "pair " + std::to_string(i));
    }
}

TEST(MrptObjectBytes, ASimplemapNeedsAScanPerPoseAndScanObjects) {
    TempDir dir;
    const auto scan =
        std::make_shared<const ObjectBytes>(io::scanObjectBytes(scans()[1].scan, "L"));
    const std::vector<TimedPose> two(2);
    try {
        exporter::writeSimplemap(two, {scan}, dir.file("a.simplemap"));
        FAIL() << "no error";
    } catch (const RuntimeError& e) {
        EXPECT_EQ(std::string(e.what()), dir.file("a.simplemap") + ": 2 poses for 1 scans");
    }
    const auto grid = std::make_shared<const ObjectBytes>(io::gridObjectBytes(grids()[0]));
    EXPECT_THROW(exporter::writeSimplemap(two, {scan, grid}, dir.file("b.simplemap")),
                 RuntimeError);
    EXPECT_FALSE(std::filesystem::exists(dir.file("b.simplemap")));
    // No scans at all is an empty simple map.
    exporter::writeSimplemap(two, {nullptr, nullptr}, dir.file("c.simplemap"));
    mrpt::maps::CSimpleMap read;
    ASSERT_TRUE(read.loadFromFile(dir.file("c.simplemap")));
    EXPECT_EQ(read.size(), 0u);
}

TEST(MrptObjectBytes, AFileInAFolderThatDoesNotExistIsAnIoErrorNamingIt) {
    TempDir dir;
    const std::string gridmap = dir.file("missing/map.gridmap");
    const std::string simplemap = dir.file("missing/map.simplemap");
    const auto expectIoError = [](const auto& write, const std::string& path) {
        try {
            write();
            ADD_FAILURE() << path << ": no error";
        } catch (const IoError& e) {
            EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
        }
    };
    expectIoError([&] { exporter::writeGridmap(grids()[0], gridmap); }, gridmap);
    const auto scan =
        std::make_shared<const ObjectBytes>(io::scanObjectBytes(scans()[1].scan, "L"));
    expectIoError([&] { exporter::writeSimplemap({TimedPose{}}, {scan}, simplemap); }, simplemap);
}
