#include <rbpf/eval/TimeIndex.h>

#include <gtest/gtest.h>

using rbpf::TimedPose;
using rbpf::eval::Pairing;
using rbpf::eval::ReferencePairing;
using rbpf::eval::TimeIndex;

namespace {
std::vector<TimedPose> atTimes(const std::vector<double>& ts) {
    std::vector<TimedPose> v;
    for (const double t : ts) v.push_back({t, {t, 0.0, 0.0}});
    return v;
}
}  // namespace

TEST(TimeIndex, FindsNearestWithinToleranceInUnsortedInput) {
    const TimeIndex index(atTimes({3.0, 1.0, 2.0, 10.0}));
    EXPECT_EQ(index.nearest(1.0, 1e-3), std::optional<std::size_t>(1));
    EXPECT_EQ(index.nearest(2.0004, 1e-3), std::optional<std::size_t>(2));
    EXPECT_EQ(index.nearest(2.9996, 1e-3), std::optional<std::size_t>(0));
    EXPECT_EQ(index.nearest(2.5, 1e-3), std::nullopt);
    EXPECT_EQ(index.nearest(0.0, 1e-3), std::nullopt);   // before the first
    EXPECT_EQ(index.nearest(11.0, 1e-3), std::nullopt);  // after the last
    EXPECT_EQ(index.nearest(2.4, 0.5), std::optional<std::size_t>(2));
    EXPECT_EQ(index.nearest(2.6, 0.5), std::optional<std::size_t>(0));
}

TEST(TimeIndex, TieGoesToTheEarlierPose) {
    const TimeIndex index(atTimes({1.0, 2.0}));
    EXPECT_EQ(index.nearest(1.5, 1.0), std::optional<std::size_t>(0));
}

TEST(TimeIndex, EmptyIndexMatchesNothing) {
    const TimeIndex index(atTimes({}));
    EXPECT_EQ(index.nearest(0.0, 1e9), std::nullopt);
}

TEST(ReferencePairing, ByTimeLeavesOutUnmatchedPoses) {
    const auto reference = atTimes({0.0, 1.0004, 2.0, 3.0});
    const auto estimate = atTimes({0.0, 1.0, 1.5, 2.002, 3.0, 10.0});
    const ReferencePairing pairing(reference, 1e-3);
    EXPECT_EQ(pairing.pairing(), Pairing::Time);
    const auto m = pairing.match(estimate);
    ASSERT_EQ(m.size(), 3u);
    EXPECT_EQ(m[0].estimate, 0u);
    EXPECT_EQ(m[0].reference, 0u);
    EXPECT_EQ(m[1].estimate, 1u);
    EXPECT_EQ(m[1].reference, 1u);
    EXPECT_EQ(m[2].estimate, 4u);
    EXPECT_EQ(m[2].reference, 3u);
}

TEST(TimeIndex, CountsPosesThatShareATimestamp) {
    const TimeIndex distinct(atTimes({3.0, 1.0, 2.0}));
    EXPECT_EQ(distinct.repeated(), 0u);
    EXPECT_EQ(distinct.countAt(2.0), 1u);
    EXPECT_EQ(distinct.countAt(2.5), 0u);
    // Two poses at 1, three at 4 (unsorted), one at 2.
    const TimeIndex shared(atTimes({4.0, 1.0, 2.0, 4.0, 1.0, 4.0}));
    EXPECT_EQ(shared.repeated(), 5u);
    EXPECT_EQ(shared.countAt(4.0), 3u);
    EXPECT_EQ(shared.countAt(1.0), 2u);
    EXPECT_EQ(shared.countAt(2.0), 1u);
}

TEST(ReferencePairing, RepeatedTimesPairByPositionWhereTheTimesAgree) {
    // Every scan of freiburg-campus is stamped 0; the last two here carry times of their own.
    const auto reference = atTimes({0.0, 0.0, 0.0, 5.0, 6.0});
    const ReferencePairing pairing(reference, 1e-3);
    EXPECT_EQ(pairing.pairing(), Pairing::Order);
    EXPECT_EQ(pairing.find(1, 0.0), std::optional<std::size_t>(1));
    EXPECT_EQ(pairing.find(2, 0.0), std::optional<std::size_t>(2));
    EXPECT_EQ(pairing.find(4, 6.0), std::optional<std::size_t>(4));
    // By time the pose at 6 s is reference 4 wherever it sits; by order it must sit there.
    EXPECT_EQ(pairing.find(3, 6.0), std::nullopt);
    EXPECT_EQ(pairing.find(5, 0.0), std::nullopt);  // past the reference's end
}
