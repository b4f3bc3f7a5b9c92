// End to end: both baseline plugins through the real `rbpf` executable on aces, scored with
// `rbpf eval --json` against the reference.
#include <AcesScores.h>
#include <RunCommand.h>
#include <TempDir.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using rbpf::test::rbpfExe;
using rbpf::test::runCommand;
using rbpf::test::shellQuote;
using rbpf::test::TempDir;

namespace {

const std::string kRadish = std::string(RBPF_DATASETS_DIR) + "/radish/";

using Scores = rbpf::test::AcesScores;
using rbpf::test::scoreOnAces;

std::vector<std::vector<double>> readRows(const fs::path& p) {
    std::ifstream in(p);
    std::vector<std::vector<double>> rows;
    for (std::string line; std::getline(in, line);) {
        if (line.empty() || line[0] == '#') continue;
        std::istringstream s(line);
        std::vector<double> v;
        for (double x; s >> x;) v.push_back(x);
        rows.push_back(v);
    }
    return rows;
}

struct MapRun {
    fs::path out;
    int exit_code = -1;
    std::string output;
};

/// `rbpf map` on aces into `out`.
MapRun mapAces(const fs::path& out, const std::string& filter, int particles,
               const std::string& extra = "") {
    MapRun run;
    run.out = out;
    const auto r = runCommand(rbpfExe() + " map " + shellQuote(kRadish + "aces.clf.gz") +
                              " --filter " + filter + " --particles " + std::to_string(particles) +
                              " --seed 7 --quiet --plugin-path " + shellQuote(RBPF_PLUGIN_DIR) +
                              " " + extra + " --out " + shellQuote(run.out));
    run.exit_code = r.exit_code;
    run.output = r.output;
    return run;
}

/// Checks shared by both filters: one line per scan with the reference's timestamps, finite
/// poses, a map image, a report.
void expectSaneOutputs(const MapRun& run) {
    for (const char* f :
         {"map.png", "map.pgm", "map.yaml", "trajectory.txt", "odometry.txt", "report.json"})
        EXPECT_TRUE(fs::exists(run.out / f) && fs::file_size(run.out / f) > 0) << f;
    const auto traj = readRows(run.out / "trajectory.txt");
    const auto ref = readRows(kRadish + "aces.ref.txt");
    ASSERT_EQ(traj.size(), 440u);
    ASSERT_EQ(ref.size(), 440u);
    for (std::size_t i = 0; i < traj.size(); ++i) {
        ASSERT_EQ(traj[i].size(), 4u) << "line " << i;
        EXPECT_NEAR(traj[i][0], ref[i][0], 1e-3) << "line " << i;
        for (double v : traj[i]) EXPECT_TRUE(std::isfinite(v)) << "line " << i;
    }
    EXPECT_EQ(readRows(run.out / "odometry.txt").size(), 440u);
}

}  // namespace

// One TEST per filter: CTest runs every TEST in its own process, so a shared fixture would map
// aces once per TEST.
TEST(BaselinesCli, GaussianResamplingMapsAcesBetterThanOdometry) {
    const TempDir dir;
    const MapRun run = mapAces(dir.dir(), "gaussian-resampling", 30);
    ASSERT_EQ(run.exit_code, 0) << run.output;
    expectSaneOutputs(run);
    const Scores f = scoreOnAces(run.out / "trajectory.txt");
    const Scores o = scoreOnAces(run.out / "odometry.txt");
    std::printf(
        "aces gaussian-resampling (30 particles, seed 7): ATE %.3f m, local %.4f m, loop "
        "%.3f m; odometry: ATE %.3f m, local %.4f m, loop %.3f m\n",
        f.ate, f.local, f.loops, o.ate, o.local, o.loops);
    EXPECT_LT(f.ate, o.ate);
    EXPECT_LT(f.loops, o.loops);
    EXPECT_LT(f.local, 0.5) << "locally smooth";

    std::ifstream in(run.out / "report.json");
    const std::string report((std::istreambuf_iterator<char>(in)), {});
    std::smatch m;
    ASSERT_TRUE(std::regex_search(report, m, std::regex("\"resampling_count\"\\s*:\\s*([0-9]+)")));
    EXPECT_GT(std::stoi(m[1]), 0);
    EXPECT_NE(report.find("\"mutations\""), std::string::npos) << "dispersed particles counted";
    EXPECT_NE(report.find("\"bandwidth_scale\""), std::string::npos);
}

TEST(BaselinesCli, MrptRbpfMapsAcesSanelyAndQuietly) {
    // MRPT copies a full grid per particle on every resampling: 10 particles keep the test
    // short; the 30-particle figures are measured outside the test suite.
    const TempDir dir;
    const MapRun run = mapAces(dir.dir(), "mrpt-rbpf", 10);
    ASSERT_EQ(run.exit_code, 0) << run.output;
    expectSaneOutputs(run);
    const Scores f = scoreOnAces(run.out / "trajectory.txt");
    const Scores o = scoreOnAces(run.out / "odometry.txt");
    std::printf(
        "aces mrpt-rbpf (pfOptimalProposal, 10 particles, seed 7): ATE %.3f m, local "
        "%.4f m, loop %.3f m; odometry: ATE %.3f m, local %.4f m, loop %.3f m\n",
        f.ate, f.local, f.loops, o.ate, o.local, o.loops);
    // Sane, not good (MRPT's own rbpf-slam does poorly on these logs): within twice
    // odometry's error, locally smooth.
    EXPECT_LT(f.ate, 2.0 * o.ate);
    EXPECT_LT(f.local, 1.0);
    // The map covers the building (aces is about 60 m x 60 m at 5 cm), not a point.
    EXPECT_GT(fs::file_size(run.out / "map.pgm"), 400u * 400u);
    // The memory report.json counts is where the memory goes: the run takes at most twice
    // the grids it reports plus what the libraries take alone (about 120 MB). With MRPT's
    // likelihood cache on (a double per cell per particle, uncounted) it took 4 times that.
    std::ifstream in(run.out / "report.json");
    const std::string report((std::istreambuf_iterator<char>(in)), {});
    std::smatch rss, grids;
    ASSERT_TRUE(
        std::regex_search(report, rss, std::regex("\"peak_rss_bytes\"\\s*:\\s*([0-9.e+]+)")));
    ASSERT_TRUE(
        std::regex_search(report, grids, std::regex("\"map_bytes_total\"\\s*:\\s*([0-9.e+]+)")));
    const double rss_mb = std::stod(rss[1]) / 1048576.0, grids_mb = std::stod(grids[1]) / 1048576.0;
    std::printf("peak RSS %.0f MB, grids %.0f MB\n", rss_mb, grids_mb);
#ifndef __SANITIZE_ADDRESS__  // AddressSanitizer's shadow memory and quarantine come on top
    EXPECT_LE(rss_mb, 2.0 * grids_mb + 200.0);
#endif
    // --quiet: no MRPT log lines on the console.
    for (const char* tag :
         {"[CMetricMapBuilderRBPF", "[PF_implementation", "[CParticleFilter", "WARN", "DEBUG"})
        EXPECT_EQ(run.output.find(tag), std::string::npos) << tag << " in:\n" << run.output;
}
