#include "Datasets.h"
#include "ReadFile.h"
#include "RunCommand.h"
#include "TempDir.h"

#include <gtest/gtest.h>

#include <sys/wait.h>
#include <cstdlib>
#include <string>

using rbpf::test::shellQuote;
using rbpf::test::TempDir;

namespace {

using rbpf::test::CliRun;

// Runs `rbpf eval <args>` from this build, stdout and stderr kept apart.
CliRun rbpfEval(const std::string& args) { return rbpf::test::runRbpf("eval " + args); }

const std::string kRadish = std::string(RBPF_DATASETS_DIR) + "/radish/";

}  // namespace

TEST(EvalCli, TextReportOnIntelAgainstItself) {
    TempDir dir;
    const std::string ref = shellQuote(kRadish + "intel.ref.txt");
    const CliRun r = rbpfEval("--estimate " + ref + " --reference " + ref + " --relations " +
                              shellQuote(kRadish + "intel.relations"));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.out.find("rmse 0.000000"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("matched 910  unmatched 0"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("intel.relations"), std::string::npos) << r.out;
}

TEST(EvalCli, JsonReport) {
    TempDir dir;
    const std::string ref = dir.write("ref.txt", "1 0 0 0\n2 1 0 0\n3 1 1 1.5707963\n");
    const std::string est = dir.write("est.txt", "1 0 0 0\n2 2 0 0\n3 2 1 1.5707963\n");
    const std::string rel = dir.write("a.relations", "1 2 1 0 0 0 0 0\n2 3 0 1 0 0 0 1.5707963\n");
    const CliRun r =
        rbpfEval("--json --estimate=" + shellQuote(est) + " --reference " + shellQuote(ref) +
                 " --relations " + shellQuote(rel) + " --relations " + shellQuote(rel));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(r.out.front(), '{');
    EXPECT_NE(r.out.find("\"ate\": {"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("\"matched\": 3"), std::string::npos) << r.out;
    // Relation 1->2: estimated (2,0,0) vs (1,0,0): |e| = 1; 2->3 exact: mean 0.5, std 0.5.
    EXPECT_NE(r.out.find("\"translation\": {\n        \"mean\": 0.5,\n        \"std\": 0.5"),
              std::string::npos)
        << r.out;
    EXPECT_NE(r.out.find("\"count\": 2"), std::string::npos) << r.out;
    // One object per --relations.
    EXPECT_NE(r.out.find("\"file\""), r.out.rfind("\"file\"")) << r.out;
}

TEST(EvalCli, MissingFileExitsTwoNamingIt) {
    TempDir dir;
    const std::string ref = dir.write("ref.txt", "1 0 0 0\n");
    const std::string missing = dir.file("no-such-estimate.txt");
    const CliRun r =
        rbpfEval("--estimate " + shellQuote(missing) + " --reference " + shellQuote(ref));
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find(missing), std::string::npos) << r.err;
}

TEST(EvalCli, BadLineExitsTwoNamingFileAndLine) {
    TempDir dir;
    const std::string ref = dir.write("ref.txt", "1 0 0 0\n# c\n2 x 0 0\n");
    const CliRun r = rbpfEval("--estimate " + shellQuote(ref) + " --reference " + shellQuote(ref));
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find(ref + ":3:"), std::string::npos) << r.err;
}

TEST(EvalCli, MissingArgumentExitsOne) {
    TempDir dir;
    const std::string ref = dir.write("ref.txt", "1 0 0 0\n");
    CliRun r = rbpfEval("--estimate " + shellQuote(ref));
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_NE(r.err.find("--reference"), std::string::npos) << r.err;

    r = rbpfEval("--reference " + shellQuote(ref) + " --estimate");
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_NE(r.err.find("--estimate"), std::string::npos) << r.err;

    r = rbpfEval("--estimate " + shellQuote(ref) + " --reference " + shellQuote(ref) + " --bogus");
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_NE(r.err.find("--bogus"), std::string::npos) << r.err;

    r = rbpfEval("--estimate " + shellQuote(ref) + " --reference " + shellQuote(ref) +
                 " --tolerance abc");
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_NE(r.err.find("--tolerance"), std::string::npos) << r.err;
}

TEST(EvalCli, NoCommonTimestampsExitsTwo) {
    TempDir dir;
    const std::string ref = dir.write("ref.txt", "1 0 0 0\n2 1 0 0\n");
    const std::string est = dir.write("est.txt", "1.5 0 0 0\n");
    CliRun r = rbpfEval("--estimate " + shellQuote(est) + " --reference " + shellQuote(ref));
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find(est), std::string::npos) << r.err;
    // A wider tolerance pairs them.
    r = rbpfEval("--estimate " + shellQuote(est) + " --reference " + shellQuote(ref) +
                 " --tolerance 0.5");
    EXPECT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.out.find("matched 1  unmatched 0"), std::string::npos) << r.out;
}

// freiburg-campus stamps every scan 0 (and infinite-corridor nearly every one 4294970000):
// the ATE pairs scans by order and says so; its relations cannot name poses, an error.
LARGE_LOG_TEST(EvalCli, LogWithOneTimestampForAllScans) {
    TempDir dir;
    const std::string ref = shellQuote(kRadish + "freiburg-campus.ref.txt");
    CliRun r = rbpfEval("--estimate " + ref + " --reference " + ref);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.out.find("rmse 0.000000"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("matched 2008  unmatched 0"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("paired by scan order: 2008 reference poses"), std::string::npos) << r.out;
    const std::string rel = kRadish + "freiburg-campus.relations";
    r = rbpfEval("--estimate " + ref + " --reference " + ref + " --relations " + shellQuote(rel));
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find(rel), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("none can be scored"), std::string::npos) << r.err;
}

namespace {

/// `timestamp x 0 0` lines, x = step * i for i = 0..n.
std::string straightLine(double step, int n) {
    std::string s;
    for (int i = 0; i <= n; ++i) s += std::to_string(i) + " " + std::to_string(step * i) + " 0 0\n";
    return s;
}

}  // namespace

TEST(EvalCli, MotionNoiseScoresTheEstimateAsOdometry) {
    TempDir dir;
    // The odometry says 0.25 m a scan, the reference 0.275: at linear_update 0.9 m an update
    // every 4 scans, each 0.1 m short against sigma_x = 0.1 * 1 m + 0.01 m.
    const std::string odo = dir.write("odometry.txt", straightLine(0.25, 100));
    const std::string ref = dir.write("ref.txt", straightLine(0.275, 100));
    const std::string files = " --estimate " + shellQuote(odo) + " --reference " + shellQuote(ref);
    CliRun r = rbpfEval("--motion-noise --set linear_update=0.9" + files);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(
        r.out.find(
            "one per update (after 0.9 m travelled or 0.5 rad turned), against E1 with srr 0.1, "
            "srt 0.2, str 0.1, stt 0.2"),
        std::string::npos)
        << r.out;
    EXPECT_NE(r.out.find("RMS error / sigma  x 0.909  y 0.000  theta 0.000  all 0.525  "
                         "increments 25  unmatched 0"),
              std::string::npos)
        << r.out;
    // A model twice as wide in x/y reads about half as wide.
    r = rbpfEval(
        "--json --motion-noise --set linear_update=0.9 --set srr=0.2 --set "
        "sigma0=0.02" +
        files);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.out.find("\"motion_noise\": {"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("\"srr\": 0.2"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("\"increments\": 25"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("\"x\": 0.4545"), std::string::npos) << r.out;
    // Without the flag there is no such section.
    r = rbpfEval(files);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(r.out.find("motion noise"), std::string::npos) << r.out;
}

TEST(EvalCli, MotionNoiseBadInputIsNamed) {
    TempDir dir;
    const std::string odo = dir.write("odometry.txt", straightLine(0.25, 100));
    const std::string files = " --estimate " + shellQuote(odo) + " --reference " + shellQuote(odo);
    const struct {
        const char* args;
        const char* message;
    } cases[] = {
        {"--motion-noise --set resolution=0.1", "--set resolution: not a motion-model key"},
        {"--motion-noise --set srr=abc", "--set srr"},
        {"--motion-noise --set srr=-1", "--set srr"},
        {"--motion-noise --set srr", "expected key=value"},
        {"--set srr=0.2", "only with --motion-noise"},
    };
    for (const auto& c : cases) {
        const CliRun r = rbpfEval(c.args + files);
        EXPECT_EQ(r.exit_code, 1) << c.args;
        EXPECT_NE(r.err.find(c.message), std::string::npos) << c.args << ": " << r.err;
    }
    // 2.5 m in all: no update at linear_update 5 m.
    const CliRun r =
        rbpfEval("--motion-noise --set linear_update=5 --set angular_update=5 --estimate " +
                 shellQuote(dir.write("short.txt", straightLine(0.25, 10))) + " --reference " +
                 shellQuote(odo));
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find("short.txt"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("no odometry increment to score"), std::string::npos) << r.err;
}
