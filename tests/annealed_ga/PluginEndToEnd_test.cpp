// End to end: the annealed-ga plugin through the real `rbpf map`, scored by `rbpf eval`.
#include <AcesScores.h>
#include <RunCommand.h>
#include <TempDir.h>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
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

void runMode(const std::string& mode) {
    const TempDir dir;
    const fs::path& out = dir.dir();
    const auto r = runCommand(rbpfExe() + " map " + shellQuote(kRadish + "aces.clf.gz") +
                              " --filter annealed-ga --plugin-path " + shellQuote(RBPF_PLUGIN_DIR) +
                              " --particles 8 --seed 3 --set mode=" + mode + " --quiet --out " +
                              shellQuote(out));
    ASSERT_EQ(r.exit_code, 0) << r.output;
    std::ifstream report(out / "report.json");
    std::stringstream text;
    text << report.rdbuf();
    EXPECT_NE(text.str().find("\"annealed-ga\""), std::string::npos);
    EXPECT_NE(text.str().find("\"ga_round\""), std::string::npos);  // its own diagnostic
    const Scores f = scoreOnAces(out / "trajectory.txt");
    const Scores o = scoreOnAces(out / "odometry.txt");
    std::printf(
        "aces, annealed-ga mode %s, 8 particles: ATE %.3f m (odometry %.3f), local %.4f m "
        "(%.4f), loops %.3f m (%.3f)\n",
        mode.c_str(), f.ate, o.ate, f.local, o.local, f.loops, o.loops);
    // Globally far better than odometry (measured: ATE 0.27-0.89 m vs 5.42 m, loops 0.15-1.45 m
    // vs 8.29 m). Locally aces odometry is already good (0.095 m): the filter must not be
    // worse than it by more than 10 %.
    EXPECT_LT(f.ate, 0.25 * o.ate);
    EXPECT_LT(f.loops, 0.25 * o.loops);
    EXPECT_LT(f.local, 1.1 * o.local);
}

TEST(AnnealedGaPlugin, ModePBeatsOdometryOnAces) { runMode("P"); }
TEST(AnnealedGaPlugin, ModeSBeatsOdometryOnAces) { runMode("S"); }

TEST(AnnealedGaPlugin, ListedByRbpfFilters) {
    const auto r = runCommand(rbpfExe() + " filters --plugin-path " + shellQuote(RBPF_PLUGIN_DIR));
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find("annealed-ga"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("alpha_schedule"), std::string::npos);
}

// MRPT's ICP lives in mrpt-slam, which brings mrpt-vision, OpenCV's GUI and Qt along: the
// matcher's library is loaded only by runs that choose matcher=icp (glibc's LD_DEBUG=files names
// every library a process loads), and such a run maps.
TEST(AnnealedGaPlugin, LoadsMrptSlamOnlyForTheIcpMatcher) {
    for (const std::string matcher : {"hill", "icp"}) {
        const TempDir dir;
        const auto r = runCommand(
            "LD_DEBUG=files " + rbpfExe() + " map " + shellQuote(kRadish + "aces.clf.gz") +
            " --filter annealed-ga --plugin-path " + shellQuote(RBPF_PLUGIN_DIR) +
            " --particles 2 --set matcher=" + matcher +
            " --set output.octomap=false --quiet --out " + shellQuote(dir.dir()) + " 2>&1");
        ASSERT_EQ(r.exit_code, 0) << matcher << "\n" << r.output.substr(0, 2000);
        const bool slam = r.output.find("file=libmrpt-slam.so") != std::string::npos;
        const bool icp = r.output.find("librbpf-annealed-ga-icp.so") != std::string::npos;
        EXPECT_EQ(slam, matcher == "icp") << matcher;
        EXPECT_EQ(icp, matcher == "icp") << matcher;
        EXPECT_TRUE(fs::exists(dir.dir() / "trajectory.txt")) << matcher;
    }
}

}  // namespace
