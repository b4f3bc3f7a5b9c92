#include <rbpf/eval/Ate.h>

#include <gtest/gtest.h>

#include <cmath>

using rbpf::Pose2;
using rbpf::TimedPose;
using rbpf::eval::alignSE2;
using rbpf::eval::computeAte;

namespace {

std::vector<TimedPose> path(const std::vector<Pose2>& poses, double t0 = 100.0) {
    std::vector<TimedPose> v;
    for (std::size_t i = 0; i < poses.size(); ++i) v.push_back({t0 + 0.5 * i, poses[i]});
    return v;
}

std::vector<TimedPose> moved(const Pose2& transform, std::vector<TimedPose> v) {
    for (auto& p : v) p.pose = transform.oplus(p.pose);
    return v;
}

const std::vector<Pose2> kReference = {
    {0.0, 0.0, 0.0}, {1.0, 0.0, 0.3}, {1.0, 1.0, 1.2}, {0.0, 2.0, 2.5}, {3.0, 1.0, -1.0}};

}  // namespace

TEST(Ate, RigidlyMovedCopyHasZeroError) {
    const auto reference = path(kReference);
    const Pose2 t{2.0, -1.0, 30.0 * M_PI / 180.0};
    const auto r = computeAte(moved(t, reference), reference);
    EXPECT_EQ(r.matched, 5u);
    EXPECT_EQ(r.unmatched, 0u);
    EXPECT_NEAR(r.rmse, 0.0, 1e-12);
    EXPECT_NEAR(r.max, 0.0, 1e-12);
    // The alignment undoes the transform.
    const Pose2 inv = t.inverse();
    EXPECT_NEAR(r.alignment.x, inv.x, 1e-12);
    EXPECT_NEAR(r.alignment.y, inv.y, 1e-12);
    EXPECT_NEAR(r.alignment.theta, inv.theta, 1e-12);
}

TEST(Ate, HandComputedScaledTrack) {
    // Reference x = 0,1,2,3 on a line; the estimate is twice as long: x = 0,2,4,6.
    // Best rigid fit: no rotation, centroid 3 onto centroid 1.5, so the aligned estimate is
    // -1.5, 0.5, 2.5, 4.5 and the errors are 1.5, 0.5, 0.5, 1.5:
    // RMSE = sqrt((2.25 + 0.25 + 0.25 + 2.25) / 4) = sqrt(1.25); mean = median = 1; max = 1.5.
    // A rigid move of the estimate must not change any of that.
    const auto reference = path({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}});
    const auto estimate =
        moved({-4.0, 7.0, 2.0}, path({{0, 0, 0}, {2, 0, 0}, {4, 0, 0}, {6, 0, 0}}));
    const auto r = computeAte(estimate, reference);
    EXPECT_EQ(r.matched, 4u);
    EXPECT_NEAR(r.rmse, std::sqrt(1.25), 1e-12);
    EXPECT_NEAR(r.mean, 1.0, 1e-12);
    EXPECT_NEAR(r.median, 1.0, 1e-12);
    EXPECT_NEAR(r.max, 1.5, 1e-12);
}

TEST(Ate, HeadingDoesNotCount) {
    auto reference = path(kReference);
    auto estimate = reference;
    for (auto& p : estimate) p.pose.theta += 0.7;
    EXPECT_NEAR(computeAte(estimate, reference).rmse, 0.0, 1e-12);
}

TEST(Ate, HandComputedBentTrackWithUnmatchedPoses) {
    // Reference (0,0), (2,0), (4,0); estimate (0,0), (2,0), (4,3).
    // Centroids (2,0) and (2,1); centred estimate (-2,-1), (0,-1), (2,2), centred reference
    // (-2,0), (0,0), (2,0). H00 = 8, H11 = 0, H01 = 0, H10 = 6, so phi = atan2(-6, 8):
    // cos 0.8, sin -0.6. Rotated centred estimate (-2.2,0.4), (-0.6,-0.8), (2.8,0.4);
    // residuals (-0.2,0.4), (-0.6,-0.8), (0.8,0.4): errors sqrt(0.2), 1, sqrt(0.8).
    // RMSE = sqrt(2/3), mean = (sqrt(0.2) + 1 + sqrt(0.8)) / 3, median sqrt(0.8), max 1.
    // Two more estimate poses have no reference pose within 1 ms (one half-way between two).
    const auto reference = path({{0, 0, 0}, {2, 0, 0}, {4, 0, 0}});
    auto estimate = path({{0, 0, 0}, {2, 0, 0}, {4, 3, 0}});
    estimate.push_back({1000.0, {9, 9, 0}});
    estimate.push_back({100.25, {9, 9, 0}});
    const auto r = computeAte(estimate, reference);
    EXPECT_EQ(r.matched, 3u);
    EXPECT_EQ(r.unmatched, 2u);
    EXPECT_NEAR(r.rmse, std::sqrt(2.0 / 3.0), 1e-12);
    EXPECT_NEAR(r.mean, (std::sqrt(0.2) + 1.0 + std::sqrt(0.8)) / 3.0, 1e-12);
    EXPECT_NEAR(r.median, std::sqrt(0.8), 1e-12);
    EXPECT_NEAR(r.max, 1.0, 1e-12);
    EXPECT_NEAR(r.alignment.theta, std::atan2(-0.6, 0.8), 1e-12);
    // Per matched pose, in the estimate's order: its index, position and heading error (all
    // headings 0, so the heading error is the alignment's rotation).
    ASSERT_EQ(r.errors.size(), 3u);
    ASSERT_EQ(r.indices.size(), 3u);
    ASSERT_EQ(r.heading_errors.size(), 3u);
    EXPECT_NEAR(r.errors[0], std::sqrt(0.2), 1e-12);
    EXPECT_NEAR(r.errors[1], 1.0, 1e-12);
    EXPECT_NEAR(r.errors[2], std::sqrt(0.8), 1e-12);
    EXPECT_EQ(r.indices[2], 2u);
    EXPECT_NEAR(r.heading_errors[2], std::atan2(-0.6, 0.8), 1e-12);
}

TEST(Ate, AlignmentMinimisesSquaredError) {
    // The closed form must beat small perturbations of itself (a least-squares optimum).
    const std::vector<Pose2> a = {{0, 0, 0}, {1, 0.2, 0}, {2.1, 1, 0}, {0.5, 1.7, 0}};
    const std::vector<Pose2> b = {{1, 1, 0}, {1.1, 2.1, 0}, {0.1, 3.0, 0}, {-0.5, 1.4, 0}};
    const auto cost = [&](const Pose2& t) {
        double c = 0.0;
        for (std::size_t i = 0; i < a.size(); ++i) {
            const Pose2 m = t.oplus(a[i]);
            c += (m.x - b[i].x) * (m.x - b[i].x) + (m.y - b[i].y) * (m.y - b[i].y);
        }
        return c;
    };
    const Pose2 best = alignSE2(a, b);
    const double c0 = cost(best);
    for (const Pose2 d : {Pose2{1e-3, 0, 0}, Pose2{-1e-3, 0, 0}, Pose2{0, 1e-3, 0},
                          Pose2{0, -1e-3, 0}, Pose2{0, 0, 1e-3}, Pose2{0, 0, -1e-3}}) {
        EXPECT_GT(cost({best.x + d.x, best.y + d.y, best.theta + d.theta}), c0);
    }
}

TEST(Ate, NothingMatchedGivesNaN) {
    const auto r = computeAte(path(kReference, 0.0), path(kReference, 500.0));
    EXPECT_EQ(r.matched, 0u);
    EXPECT_EQ(r.unmatched, 5u);
    EXPECT_TRUE(std::isnan(r.rmse));
    EXPECT_TRUE(std::isnan(r.median));
}

TEST(Ate, AlignSE2RejectsSizeMismatch) {
    EXPECT_THROW(alignSE2({{0, 0, 0}}, {}), std::invalid_argument);
}

TEST(Ate, DistinctReferenceTimesPairByTime) {
    const auto reference = path(kReference);
    const auto r = computeAte(reference, reference);
    EXPECT_EQ(r.pairing(), rbpf::eval::Pairing::Time);
    EXPECT_EQ(r.reference_repeats, 0u);
}

TEST(Ate, RepeatedReferenceTimesPairByScanOrder) {
    // Every pose stamped 0 (freiburg-campus): nearest-in-time would pair every estimate pose
    // with the first reference pose; the i-th with the i-th is the only pairing left.
    auto reference = path(kReference);
    for (auto& p : reference) p.t = 0.0;
    const Pose2 t{2.0, -1.0, 0.5};
    const auto r = computeAte(moved(t, reference), reference);
    EXPECT_EQ(r.pairing(), rbpf::eval::Pairing::Order);
    EXPECT_EQ(r.reference_repeats, 5u);
    EXPECT_EQ(r.matched, 5u);
    EXPECT_NEAR(r.rmse, 0.0, 1e-12);
    // A prefix of the scans (a run in progress) pairs with the first reference poses.
    auto prefix = moved(t, reference);
    prefix.resize(3);
    const auto p = computeAte(prefix, reference);
    EXPECT_EQ(p.matched, 3u);
    EXPECT_NEAR(p.rmse, 0.0, 1e-12);
}

TEST(Ate, ScanOrderPairsOnlyPosesWhoseTimesAgree) {
    // Reference times 0, 0, 1, 2, 3; the estimate lacks the scan at 1, so from there on its
    // i-th pose is not the reference's i-th, and the times say so.
    auto reference = path(kReference);
    const double times[] = {0.0, 0.0, 1.0, 2.0, 3.0};
    for (std::size_t i = 0; i < reference.size(); ++i) reference[i].t = times[i];
    std::vector<TimedPose> estimate = {reference[0], reference[1], reference[3], reference[4]};
    const auto r = computeAte(estimate, reference);
    EXPECT_EQ(r.pairing(), rbpf::eval::Pairing::Order);
    EXPECT_EQ(r.matched, 2u);
    EXPECT_EQ(r.unmatched, 2u);
}
