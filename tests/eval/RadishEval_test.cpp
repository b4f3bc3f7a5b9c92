#include <rbpf/eval/Ate.h>
#include <rbpf/eval/RelativeError.h>
#include <rbpf/eval/TrajectoryIO.h>

#include <gtest/gtest.h>
#include <zlib.h>

#include <sstream>
#include <string>

using namespace rbpf;

namespace {

const std::string kRadish = std::string(RBPF_DATASETS_DIR) + "/radish/";

// The odometry pose of each FLASER line of a gzipped CARMEN log
// (`FLASER n r1..rn x y theta odom_x odom_y odom_theta ts host ts`, x y theta = odometry).
std::vector<TimedPose> flaserOdometry(const std::string& path) {
    std::vector<TimedPose> out;
    gzFile f = gzopen(path.c_str(), "rb");
    if (!f) return out;
    std::string line;
    char buf[65536];
    while (gzgets(f, buf, sizeof buf)) {
        line = buf;
        if (line.rfind("FLASER ", 0) != 0) continue;
        std::istringstream in(line);
        std::string tag;
        std::size_t n = 0;
        in >> tag >> n;
        double skip = 0.0;
        for (std::size_t i = 0; i < n; ++i) in >> skip;
        TimedPose p;
        double ox = 0.0, oy = 0.0, oth = 0.0;
        in >> p.pose.x >> p.pose.y >> p.pose.theta >> ox >> oy >> oth >> p.t;
        if (in) out.push_back(p);
    }
    gzclose(f);
    return out;
}

}  // namespace

TEST(RadishEval, IntelReferenceAgainstItselfIsZero) {
    const auto ref = eval::readTrajectory(kRadish + "intel.ref.txt");
    ASSERT_EQ(ref.size(), 910u);
    const auto ate = eval::computeAte(ref, ref);
    EXPECT_EQ(ate.matched, 910u);
    EXPECT_EQ(ate.unmatched, 0u);
    EXPECT_NEAR(ate.rmse, 0.0, 1e-9);
    EXPECT_NEAR(ate.max, 0.0, 1e-9);

    // The relations were computed from the same poses and printed with 6 decimals, so the
    // residual is rounding only.
    for (const char* name : {"intel.relations", "intel.loops"}) {
        const auto rel = eval::readRelations(kRadish + name);
        const auto r = eval::computeRelativeError(ref, rel);
        EXPECT_EQ(r.unmatched, 0u) << name;
        EXPECT_EQ(r.count, rel.size()) << name;
        EXPECT_GT(r.count, 900u) << name;
        EXPECT_LT(r.translation_mean, 1e-5) << name;
        EXPECT_LT(r.rotation_mean_deg, 1e-3) << name;
    }
}

TEST(RadishEval, IntelOdometryMatchesTheDatasetReadme) {
    // datasets/README.md: dead-reckoning odometry alone on intel scores ATE 24.0 m, local
    // relative error 0.186 m / 5.80 deg, loop relative error 28.4 m.
    const auto odom = flaserOdometry(kRadish + "intel.clf.gz");
    ASSERT_EQ(odom.size(), 910u);
    const auto ref = eval::readTrajectory(kRadish + "intel.ref.txt");
    const auto ate = eval::computeAte(odom, ref);
    EXPECT_EQ(ate.matched, 910u);
    EXPECT_NEAR(ate.rmse, 24.0, 0.05);

    const auto local =
        eval::computeRelativeError(odom, eval::readRelations(kRadish + "intel.relations"));
    EXPECT_EQ(local.unmatched, 0u);
    EXPECT_NEAR(local.translation_mean, 0.186, 0.0005);
    EXPECT_NEAR(local.rotation_mean_deg, 5.80, 0.005);

    const auto loops =
        eval::computeRelativeError(odom, eval::readRelations(kRadish + "intel.loops"));
    EXPECT_EQ(loops.unmatched, 0u);
    EXPECT_NEAR(loops.translation_mean, 28.4, 0.05);
}
