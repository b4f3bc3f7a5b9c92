// End to end: `rbpf map` on a real log, scored by `rbpf eval` against the reference.
#include <ReadFile.h>
#include <RunCommand.h>
#include <TempDir.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>

namespace fs = std::filesystem;
using rbpf::test::rbpfExe;
using rbpf::test::readFile;
using rbpf::test::runCommand;
using rbpf::test::shellQuote;
using rbpf::test::TempDir;

namespace {

const std::string kRadish = std::string(RBPF_DATASETS_DIR) + "/radish/";

using rbpf::test::countDataLines;

struct EvalFigures {
    double ate = 1e9, local = 1e9, loop = 1e9;
};

double jsonNumber(const std::string& text, const std::regex& re, std::size_t nth) {
    auto it = std::sregex_iterator(text.begin(), text.end(), re);
    for (std::size_t i = 0; i < nth && it != std::sregex_iterator(); ++i) ++it;
    return it == std::sregex_iterator() ? 1e9 : std::stod((*it)[1]);
}

/// ATE and mean translational relative errors (local, loop) of `estimate` on aces.
EvalFigures evaluate(const fs::path& estimate) {
    const auto r = runCommand(rbpfExe() + " eval --json --estimate " + shellQuote(estimate) +
                              " --reference " + shellQuote(kRadish + "aces.ref.txt") +
                              " --relations " + shellQuote(kRadish + "aces.relations") +
                              " --relations " + shellQuote(kRadish + "aces.loops"));
    EXPECT_EQ(r.exit_code, 0) << r.output;
    const std::regex rmse("\"rmse\"\\s*:\\s*([0-9.eE+-]+)");
    const std::regex trans("\"translation\"\\s*:\\s*\\{\\s*\"mean\"\\s*:\\s*([0-9.eE+-]+)");
    return {jsonNumber(r.output, rmse, 0), jsonNumber(r.output, trans, 0),
            jsonNumber(r.output, trans, 1)};
}

/// `rbpf map` on aces into `out`.
void mapAces(const fs::path& out, const std::string& filter_args) {
    const auto r = runCommand(rbpfExe() + " map " + shellQuote(kRadish + "aces.clf.gz") + " " +
                              filter_args + " --out " + shellQuote(out));
    EXPECT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find((out / "map.png").string()), std::string::npos)
        << "prints where the map is: " << r.output;
}

// One run of the default filter on aces, checked for every output and for accuracy.
TEST(MapCli, BasicOnAcesWritesEveryOutputAndBeatsOdometry) {
    const TempDir dir;
    const fs::path& out = dir.dir();
    mapAces(out, "--filter basic --particles 30 --seed 7");
    for (const char* f : {"map.png", "map.pgm", "map.yaml", "map.bt", "map.gridmap",
                          "map-figure.png", "map.simplemap", "trajectory.txt", "trajectory.tum",
                          "trajectory-online.txt", "odometry.txt", "report.json"})
        EXPECT_TRUE(fs::exists(out / f) && fs::file_size(out / f) > 0) << f;

    // One line per scan (aces has 440).
    EXPECT_EQ(countDataLines(out / "trajectory.txt"), 440u);
    EXPECT_EQ(countDataLines(out / "trajectory-online.txt"), 440u);
    EXPECT_EQ(countDataLines(out / "odometry.txt"), 440u);
    EXPECT_EQ(countDataLines(out / "trajectory.tum"), 440u);

    const std::string json = readFile(out / "report.json");
    for (const char* key : {"\"totals\"", "\"wall_seconds\"", "\"cpu_seconds\"",
                            "\"peak_rss_bytes\"", "\"map_bytes_per_particle\"",
                            "\"resampling_count\"", "\"steps\"", "\"n_eff\"", "\"seed\": 7"})
        EXPECT_NE(json.find(key), std::string::npos) << key;

    // Better than dead reckoning: globally (ATE, loops) and locally (relations).
    const EvalFigures filter = evaluate(out / "trajectory.txt");
    const EvalFigures odometry = evaluate(out / "odometry.txt");
    std::printf(
        "aces basic: ATE %.3f local %.3f loop %.3f m; odometry: ATE %.3f local %.3f loop %.3f m\n",
        filter.ate, filter.local, filter.loop, odometry.ate, odometry.local, odometry.loop);
    EXPECT_LT(filter.ate, odometry.ate);
    EXPECT_LT(filter.local, odometry.local);
    EXPECT_LT(filter.loop, odometry.loop);
}

// A file that cannot be written (here map.pgm and map.bt are folders already) is reported, by
// name, with a non-zero exit; every other output is still written.
TEST(MapCli, AFileThatCannotBeWrittenCostsNoOtherOutput) {
    const TempDir dir;
    const fs::path& out = dir.dir();
    for (const char* blocked : {"map.pgm", "map.bt"}) {
        fs::create_directories(out / blocked);
        std::ofstream(out / blocked / "keep") << "x";
    }
    const auto r = runCommand(rbpfExe() + " map " + shellQuote(kRadish + "aces.clf.gz") +
                              " --filter basic --particles 5 --quiet --out " + shellQuote(out));
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find((out / "map.pgm").string()), std::string::npos) << r.output;
    EXPECT_NE(r.output.find((out / "map.bt").string()), std::string::npos) << r.output;
    for (const char* f :
         {"map.png", "map.gridmap", "map-figure.png", "map.simplemap", "trajectory.txt",
          "trajectory.tum", "trajectory-online.txt", "odometry.txt", "report.json"})
        EXPECT_TRUE(fs::is_regular_file(out / f) && fs::file_size(out / f) > 0) << f;
    EXPECT_EQ(countDataLines(out / "trajectory.txt"), 440u);
}

// What a run loads, as the dynamic linker reports it (LD_DEBUG=files names every library it
// opens, at the start and by dlopen): a CARMEN log is mapped without MRPT's observation and map
// libraries and what they bring (OpenCV's codecs, GDAL...); a rawlog opens rbpf-mrpt for them.
TEST(MapCli, ACarmenLogIsMappedWithoutMrptsObservationAndMapLibraries) {
    const TempDir dir;
    const auto loaded = [&](const std::string& log, const char* out) {
        const auto r = runCommand("LD_DEBUG=files " + rbpfExe() + " map " + shellQuote(log) +
                                  " --particles 2 --quiet --out " + shellQuote(dir.file(out)));
        EXPECT_EQ(r.exit_code, 0) << r.output.substr(r.output.size() -
                                                     std::min<std::size_t>(r.output.size(), 3000));
        EXPECT_TRUE(fs::is_regular_file(dir.file(out) + "/map.simplemap")) << out;
        return r.output;
    };
    const std::string carmen = loaded(kRadish + "aces.clf.gz", "carmen");
    EXPECT_NE(carmen.find("rbpf-plugin-annealed-ga.so"), std::string::npos) << "no LD_DEBUG";
    for (const char* heavy :
         {"libmrpt-obs", "libmrpt-maps", "libopencv_imgcodecs", "libgdal", "librbpf-mrpt"})
        EXPECT_EQ(carmen.find(heavy), std::string::npos) << heavy << " loaded for a CARMEN log";

    const std::string rawlog_path = dir.file("aces.rawlog");
    const auto converted =
        runCommand(rbpfExe() + " convert " + shellQuote(kRadish + "aces.clf.gz") + " " +
                   shellQuote(rawlog_path));
    ASSERT_EQ(converted.exit_code, 0) << converted.output;
    const std::string rawlog = loaded(rawlog_path, "rawlog");
    for (const char* needed : {"librbpf-mrpt", "libmrpt-obs"})
        EXPECT_NE(rawlog.find(needed), std::string::npos) << needed << " not loaded for a rawlog";
}

// The files are written side by side on the filter's threads: the same bytes for any count.
TEST(MapCli, EveryOutputIsTheSameWrittenOnOneThreadOrFour) {
    const TempDir dir;
    for (const char* threads : {"1", "4"}) {
        const auto r = runCommand(rbpfExe() + " map " + shellQuote(kRadish + "aces.clf.gz") +
                                  " --particles 4 --quiet --set threads=" + threads + " --out " +
                                  shellQuote(dir.file(threads)));
        ASSERT_EQ(r.exit_code, 0) << r.output;
    }
    for (const char* f : {"map.png", "map.pgm", "map.yaml", "map.bt", "map.gridmap",
                          "map-figure.png", "map.simplemap", "trajectory.txt", "trajectory.tum",
                          "trajectory-online.txt", "odometry.txt"}) {
        const std::string one = readFile(dir.file("1") + "/" + f);
        EXPECT_FALSE(one.empty()) << f;
        EXPECT_EQ(one, readFile(dir.file("4") + "/" + f)) << f;
    }
}

// The map files of a wide map (79 m beams all round, along 100 m: 16.6 M cells) are written
// from one grey image of it: the peak does not grow with the threads that write them. (With
// map.png, map.pgm and map-figure.png each rasterizing the map, 4 threads put 12-15 MB on the
// peak here. map.bt and map.gridmap written side by side instead of in turn are not caught
// here: on freiburg-campus they add 15 MB, docs/PERFORMANCE.md.)
TEST(MapCli, TheOutputsPeakDoesNotGrowWithTheThreadCount) {
    const TempDir dir;
    std::string log;
    double t = 1.0;
    for (int k = 0; k < 40; ++k)
        for (const char* theta : {"0", "3.14159"}) {
            char pose[64];
            std::snprintf(pose, sizeof pose, "%g 0 %s", 2.5 * k, theta);
            log += "ODOM " + std::string(pose) + " 0 0 0 " + std::to_string(t) + " nohost " +
                   std::to_string(t) + "\nFLASER 180";
            for (int b = 0; b < 180; ++b) log += " 79.0";
            log += " " + std::string(pose) + " " + pose + " " + std::to_string(t + 0.01) +
                   " nohost " + std::to_string(t + 0.01) + "\n";
            t += 1.0;
        }
    const std::string path = (dir.dir() / "wide.clf").string();
    std::ofstream(path) << log;
    long long peak[2] = {0, 0};
    for (int i = 0; i < 2; ++i) {
        const std::string out = dir.file(i == 0 ? "one" : "four");
        const auto r = runCommand(rbpfExe() + " map " + shellQuote(path) +
                                  " --filter basic --particles 2 --quiet --set max_usable_range=0"
                                  " --set threads=" +
                                  (i == 0 ? "1" : "4") + " --out " + shellQuote(out));
        ASSERT_EQ(r.exit_code, 0) << r.output;
        std::smatch m;
        const std::string report = readFile(out + "/report.json");
        ASSERT_TRUE(std::regex_search(report, m, std::regex("\"peak_rss_bytes\": *([0-9]+)")));
        peak[i] = std::stoll(m[1]);
    }
    // The image's size: one byte a cell (map.pgm's header).
    std::istringstream pgm(readFile(dir.file("one") + "/map.pgm"));
    std::string magic;
    long long width = 0, height = 0;
    pgm >> magic >> width >> height;
    ASSERT_GT(width * height, 16'000'000) << "the map is not as wide as the test needs";
    EXPECT_LT(peak[1] - peak[0], width * height / 4)
        << "peak " << peak[0] << " bytes on one thread, " << peak[1] << " on four";
}

TEST(MapCli, SameSeedSameTrajectoryBitForBit) {
    const TempDir dir;
    const fs::path a = dir.dir() / "a", b = dir.dir() / "b", c = dir.dir() / "c";
    mapAces(a, "--particles 10 --seed 5 --quiet");
    mapAces(b, "--particles 10 --seed 5 --quiet");
    EXPECT_EQ(readFile(a / "trajectory.txt"), readFile(b / "trajectory.txt"));
    EXPECT_EQ(readFile(a / "trajectory-online.txt"), readFile(b / "trajectory-online.txt"));
    mapAces(c, "--particles 10 --seed 6 --quiet");
    EXPECT_NE(readFile(a / "trajectory.txt"), readFile(c / "trajectory.txt"))
        << "a different seed should give a different path";
}

TEST(MapCliConfig, PrintConfigEchoesSetValues) {
    const auto r = runCommand(rbpfExe() + " map --print-config --particles 12 --seed 3");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find("particles: 12"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("seed: 3"), std::string::npos) << r.output;
    // With no --filter, annealed-ga at its defaults: resample-move (docs/TUNING.md).
    EXPECT_NE(r.output.find("name: annealed-ga"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("mode: S"), std::string::npos) << r.output;
}

TEST(MapCliConfig, YamlFileAndSetOverride) {
    const TempDir dir;
    const std::string cfg =
        dir.write("config.yaml",
                  "filter:\n  name: basic\n  particles: 9\n  params:\n    beta: 0.25\n"
                  "source:\n  min_range: 0.05\n");
    const auto r = runCommand(rbpfExe() + " map --print-config --config " + shellQuote(cfg) +
                              " --set beta=0.4");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find("particles: 9"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("beta: 0.4"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("min_range: 0.05"), std::string::npos) << r.output;
}

}  // namespace

namespace {

// On a terminal (a pty from `script`), `rbpf map` draws a progress line; --quiet removes it.
TEST(MapCliProgress, DrawsAProgressLineOnATerminalOnly) {
    const TempDir out;
    const std::string map = rbpfExe() + " map " + shellQuote(kRadish + "aces.clf.gz") +
                            " --particles 5 --out " + shellQuote(out.path());
    const auto tty = runCommand("script -qec " + shellQuote(map) + " /dev/null");
    ASSERT_EQ(tty.exit_code, 0) << tty.output;
    for (const char* part : {"%]", "scans/s", "ETA", "Neff"})
        EXPECT_NE(tty.output.find(part), std::string::npos) << part << " in: " << tty.output;
    const auto quiet = runCommand("script -qec " + shellQuote(map + " --quiet") + " /dev/null");
    ASSERT_EQ(quiet.exit_code, 0) << quiet.output;
    EXPECT_EQ(quiet.output.find("scans/s"), std::string::npos) << quiet.output;
    const auto piped = runCommand(map);
    EXPECT_EQ(piped.output.find("scans/s"), std::string::npos)
        << "not a terminal: " << piped.output;
}

}  // namespace
