#include <rbpf/bench/Stats.h>

#include <gtest/gtest.h>

#include <cmath>

namespace {

using rbpf::bench::meanInterval95;
using rbpf::bench::tQuantile975;

TEST(Stats, IntervalMatchesHandComputedCase) {
    // {1, 2, 3}: mean 2, s = 1, t_{0.975,2} = 4.3027 => half width 4.3027 / sqrt(3) = 2.4842.
    const auto iv = meanInterval95({1.0, 2.0, 3.0});
    EXPECT_EQ(iv.n, 3u);
    EXPECT_DOUBLE_EQ(iv.mean, 2.0);
    EXPECT_NEAR(iv.half_width, 2.4842, 1e-4) << "actual " << iv.half_width;
    EXPECT_NEAR(iv.low(), -0.4842, 1e-4);
    EXPECT_NEAR(iv.high(), 4.4842, 1e-4);
}

TEST(Stats, IntervalOfFiveValues) {
    // {2, 4, 4, 4, 6}: mean 4, s = sqrt(8 / 4) = 1.41421, t_{0.975,4} = 2.7764
    // => half width 2.7764 * 1.41421 / sqrt(5) = 1.75595.
    const auto iv = meanInterval95({2, 4, 4, 4, 6});
    EXPECT_DOUBLE_EQ(iv.mean, 4.0);
    EXPECT_NEAR(iv.half_width, 1.75595, 1e-4);
}

TEST(Stats, NanSamplesAreIgnoredAndOneSampleHasNoWidth) {
    const auto iv = meanInterval95({std::nan(""), 5.0});
    EXPECT_EQ(iv.n, 1u);
    EXPECT_DOUBLE_EQ(iv.mean, 5.0);
    EXPECT_TRUE(std::isnan(iv.half_width));
    const auto none = meanInterval95({});
    EXPECT_EQ(none.n, 0u);
    EXPECT_TRUE(std::isnan(none.mean));
    const auto same = meanInterval95({3.0, 3.0, 3.0});
    EXPECT_DOUBLE_EQ(same.half_width, 0.0);
}

TEST(Stats, TQuantileTableAndExpansionAgree) {
    EXPECT_NEAR(tQuantile975(1), 12.7062, 1e-4);
    EXPECT_NEAR(tQuantile975(9), 2.2622, 1e-4);
    EXPECT_NEAR(tQuantile975(30), 2.0423, 1e-4);
    // Published values beyond the table: nu = 40, 60, 120; and the normal limit.
    EXPECT_NEAR(tQuantile975(40), 2.0211, 2e-4);
    EXPECT_NEAR(tQuantile975(60), 2.0003, 2e-4);
    EXPECT_NEAR(tQuantile975(120), 1.9799, 2e-4);
    EXPECT_NEAR(tQuantile975(1000000), 1.95996, 1e-4);
    EXPECT_TRUE(std::isnan(tQuantile975(0)));
    for (std::size_t dof = 1; dof < 200; ++dof)
        EXPECT_GT(tQuantile975(dof), tQuantile975(dof + 1)) << "dof " << dof;
}

}  // namespace

TEST(Stats, SpreadGivesMedianWorstAndCountOverTheLimit) {
    using rbpf::bench::spreadOf;
    const auto odd = spreadOf({0.2, 3.0, 0.1, std::nan(""), 1.0}, 1.0);
    EXPECT_EQ(odd.n, 4u);
    EXPECT_DOUBLE_EQ(odd.mean, 1.075);
    EXPECT_DOUBLE_EQ(odd.median, 0.6);  // (0.2 + 1.0) / 2: four finite values
    EXPECT_DOUBLE_EQ(odd.worst, 3.0);
    EXPECT_EQ(odd.over, 1u);  // 1.0 itself is not over
    const auto three = spreadOf({5.0, 1.5, 0.5}, 1.0);
    EXPECT_DOUBLE_EQ(three.median, 1.5);
    EXPECT_EQ(three.over, 2u);
    const auto none = spreadOf({std::nan("")}, 1.0);
    EXPECT_EQ(none.n, 0u);
    EXPECT_TRUE(std::isnan(none.median));
    EXPECT_TRUE(std::isnan(none.worst));
}
