#include <rbpf/eval/RelativeError.h>

#include <gtest/gtest.h>

#include <cmath>

using rbpf::Pose2;
using rbpf::TimedPose;
using rbpf::eval::computeRelativeError;
using rbpf::eval::Relation;
using rbpf::eval::relationError;

TEST(RelativeError, HandComputedTwoRelations) {
    // Estimate: a = (0,0,0) at t=1, b = (1,0,0) at t=2, c = (1,1,pi/2) at t=3.
    // Relation (1,2), d* = (1,0,0): d = b (-) a = (1,0,0) = d*, so e = 0.
    // Relation (2,3), d* = (0, 0.5, pi/2 - 0.1): d = c (-) b = (0, 1, pi/2).
    //   e = d (-) d*: the offset (0, 0.5) rotated by -(pi/2 - 0.1) keeps its length 0.5, and
    //   e_theta = pi/2 - (pi/2 - 0.1) = 0.1 rad = 5.7295780 deg.
    // Relation (1,99): t=99 has no pose -> unmatched.
    // |e_t| = {0, 0.5}: mean 0.25, population std 0.25.
    // |e_r| = {0, 5.7295780} deg: mean 2.8647890, std 2.8647890.
    const std::vector<TimedPose> est = {
        {1.0, {0, 0, 0}}, {2.0, {1, 0, 0}}, {3.0, {1, 1, M_PI / 2}}};
    const std::vector<Relation> rel = {
        {1.0, 2.0, {1, 0, 0}}, {2.0, 3.0, {0, 0.5, M_PI / 2 - 0.1}}, {1.0, 99.0, {0, 0, 0}}};
    const auto r = computeRelativeError(est, rel);
    EXPECT_EQ(r.count, 2u);
    EXPECT_EQ(r.unmatched, 1u);
    EXPECT_NEAR(r.translation_mean, 0.25, 1e-12);
    EXPECT_NEAR(r.translation_std, 0.25, 1e-12);
    EXPECT_NEAR(r.rotation_mean_deg, 2.8647889756541, 1e-9);
    EXPECT_NEAR(r.rotation_std_deg, 2.8647889756541, 1e-9);
}

TEST(RelativeError, ErrorIsExpressedInTheReferenceDeltaFrame) {
    // d = (1, 0, 0) against d* = (0, 1, pi/2): d (-) d* = rotate((1, -1), -pi/2) = (-1, -1),
    // theta -pi/2.
    const Pose2 e = relationError({0, 0, 0}, {1, 0, 0}, {0, 1, M_PI / 2});
    EXPECT_NEAR(e.x, -1.0, 1e-12);
    EXPECT_NEAR(e.y, -1.0, 1e-12);
    EXPECT_NEAR(e.theta, -M_PI / 2, 1e-12);
}

TEST(RelativeError, InvariantToAGlobalMoveOfTheEstimate) {
    std::vector<TimedPose> est = {
        {1.0, {0, 0, 0}}, {2.0, {1, 0.1, 0.2}}, {3.0, {1.5, 1, 1.5}}, {4.0, {0.5, 2, 3.0}}};
    const std::vector<Relation> rel = {
        {1.0, 2.0, {1, 0, 0.1}}, {2.0, 4.0, {0.2, 1.8, 2.9}}, {1.0, 3.0, {1.4, 1.1, 1.4}}};
    const auto a = computeRelativeError(est, rel);
    const Pose2 t{5.0, -3.0, 2.0};
    for (auto& p : est) p.pose = t.oplus(p.pose);
    const auto b = computeRelativeError(est, rel);
    EXPECT_EQ(b.count, 3u);
    EXPECT_GT(a.translation_mean, 0.01);
    EXPECT_NEAR(a.translation_mean, b.translation_mean, 1e-12);
    EXPECT_NEAR(a.translation_std, b.translation_std, 1e-12);
    EXPECT_NEAR(a.rotation_mean_deg, b.rotation_mean_deg, 1e-9);
}

TEST(RelativeError, RotationErrorWrapsAcrossPi) {
    // Headings 3.1 and -3.1 differ by 0.0832 rad through pi, not by 6.2.
    const std::vector<TimedPose> est = {{1.0, {0, 0, 0}}, {2.0, {0, 0, 3.1}}};
    const auto r = computeRelativeError(est, {{1.0, 2.0, {0, 0, -3.1}}});
    EXPECT_NEAR(r.rotation_mean_deg, (2 * M_PI - 6.2) * 180.0 / M_PI, 1e-9);
}

TEST(RelativeError, NoMatchedRelationGivesNaN) {
    const auto r = computeRelativeError({{1.0, {0, 0, 0}}}, {{5.0, 6.0, {0, 0, 0}}});
    EXPECT_EQ(r.count, 0u);
    EXPECT_EQ(r.unmatched, 1u);
    EXPECT_TRUE(std::isnan(r.translation_mean));
}

TEST(RelativeError, RelationsAtTimesSeveralPosesShareAreAmbiguousNotScored) {
    // Poses 0 and 1 are both stamped 1.0 (as in logs that stamp scans alike); 2 and 3 are not.
    const std::vector<TimedPose> est = {
        {1.0, {0, 0, 0}}, {1.0, {5, 0, 0}}, {2.0, {1, 0, 0}}, {3.0, {2, 0, 0}}};
    const auto r = computeRelativeError(est, {{1.0, 2.0, {1, 0, 0}},     // pose at 1.0: which?
                                              {2.0, 3.0, {1, 0, 0}},     // exact: error 0
                                              {3.0, 1.0, {-2, 0, 0}}});  // ambiguous again
    EXPECT_EQ(r.count, 1u);
    EXPECT_EQ(r.ambiguous, 2u);
    EXPECT_EQ(r.unmatched, 0u);
    EXPECT_NEAR(r.translation_mean, 0.0, 1e-12);
}
