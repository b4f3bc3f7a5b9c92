#include <rbpf/sim/GroundTruthRelations.h>

#include <rbpf/eval/TrajectoryIO.h>

#include <gtest/gtest.h>

#include <cmath>

#include "TempDir.h"

namespace rbpf::sim {
namespace {

/// Two laps of a circle of radius 2 m, 100 poses per lap.
std::vector<TimedPose> circle() {
    std::vector<TimedPose> t;
    for (int k = 0; k < 200; ++k) {
        const double a = 2 * M_PI * k / 100.0;
        t.push_back({10.0 + k, {2 * std::cos(a), 2 * std::sin(a), wrapAngle(a + M_PI / 2)}});
    }
    return t;
}

TEST(GroundTruthRelations, LocalRelationsAreExactRelativePoses) {
    const auto truth = circle();
    const auto rel = localRelations(truth);
    EXPECT_EQ(rel.size(), 199u + 198u + 195u);
    for (const auto& r : rel) {
        const auto i = static_cast<std::size_t>(r.t1 - 10.0),
                   j = static_cast<std::size_t>(r.t2 - 10.0);
        ASSERT_TRUE(j - i == 1 || j - i == 2 || j - i == 5);
        const Pose2 back = truth[i].pose.oplus(r.delta);
        EXPECT_NEAR(back.x, truth[j].pose.x, 1e-12);
        EXPECT_NEAR(back.y, truth[j].pose.y, 1e-12);
    }
}

TEST(GroundTruthRelations, LoopsAreCloseRevisitsFarApartInTime) {
    const auto truth = circle();
    const auto loops = loopRelations(truth, 1.5, 30);
    ASSERT_FALSE(loops.empty());
    EXPECT_LE(loops.size(), truth.size());
    bool has_lap = false;
    for (const auto& r : loops) {
        EXPECT_GE(r.t2 - r.t1, 30.0);
        EXPECT_LT(std::hypot(r.delta.x, r.delta.y), 1.5);
        has_lap = has_lap || std::abs(r.t2 - r.t1 - 100.0) < 0.5;
    }
    EXPECT_TRUE(has_lap) << "the same place one lap later";
    EXPECT_EQ(loopRelations(truth, 1.5, 30, 7).size(), 7u);
}

TEST(GroundTruthRelations, WrittenFileReadsBackInKummerleFormat) {
    rbpf::test::TempDir dir;
    const auto rel = localRelations(circle(), {1});
    writeRelations(dir.file("r.relations"), rel);
    const auto back = eval::readRelations(dir.file("r.relations"));
    ASSERT_EQ(back.size(), rel.size());
    EXPECT_NEAR(back[3].delta.x, rel[3].delta.x, 1e-6);
    EXPECT_NEAR(back[3].delta.theta, rel[3].delta.theta, 1e-6);
    EXPECT_DOUBLE_EQ(back[3].t2, rel[3].t2);
}

}  // namespace
}  // namespace rbpf::sim
