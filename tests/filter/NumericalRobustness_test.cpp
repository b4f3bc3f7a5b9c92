// The weights stay a distribution whatever the log-weights do: increments near the underflow of
// exp() over 10^4 steps, all equal, one-hot, all non-finite (issue 25, numerical robustness).
#include <rbpf/filter/Random.h>
#include <rbpf/filter/Weights.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <vector>

using namespace rbpf::filter;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

void expectDistribution(const std::vector<double>& w, double n_eff) {
    double sum = 0.0;
    for (double v : w) {
        ASSERT_TRUE(std::isfinite(v));
        ASSERT_GE(v, 0.0);
        sum += v;
    }
    EXPECT_NEAR(sum, 1.0, 1e-12);
    EXPECT_GE(n_eff, 1.0 - 1e-12);
    EXPECT_LE(n_eff, static_cast<double>(w.size()) + 1e-9);
}

}  // namespace

TEST(NumericalRobustness, TenThousandStepsOfTinyLikelihoodsKeepTheBestParticle) {
    // Each step multiplies every weight by about exp(-700) (about 1e-304, the edge of a double);
    // particle 3 does slightly better. Linear weights would be 0 after the first step; the
    // log-domain sum keeps them apart for all 10^4 steps.
    std::vector<double> log_w(8, 0.0);
    double n_eff = 0.0;
    for (int step = 0; step < 10000; ++step) {
        for (std::size_t i = 0; i < log_w.size(); ++i)
            log_w[i] += i == 3 ? -699.999 : -700.0 - 0.0001 * static_cast<double>(i);
        const std::vector<double> w = normaliseLogWeights(log_w, n_eff);
        expectDistribution(w, n_eff);
        ASSERT_EQ(std::max_element(w.begin(), w.end()) - w.begin(), 3) << "step " << step;
    }
    EXPECT_LT(log_w[0], -6.9e6);  // the log-weights themselves stay finite doubles
    EXPECT_TRUE(std::isfinite(log_w[0]));
}

TEST(NumericalRobustness, AllEqualOneHotAndAllNonFiniteWeights) {
    double n_eff = 0.0;
    const auto equal = normaliseLogWeights(std::vector<double>(5, -1e300), n_eff);
    expectDistribution(equal, n_eff);
    for (double w : equal) EXPECT_DOUBLE_EQ(w, 0.2);
    EXPECT_NEAR(n_eff, 5.0, 1e-12);

    const auto one_hot = normaliseLogWeights({-kInf, -kInf, -3.0, -kInf}, n_eff);
    expectDistribution(one_hot, n_eff);
    EXPECT_DOUBLE_EQ(one_hot[2], 1.0);
    EXPECT_NEAR(n_eff, 1.0, 1e-12);
    Random rng(7);
    const auto copies = systematicIndices(one_hot, rng);
    EXPECT_EQ(copies, std::vector<std::size_t>(4, 2));

    // A NaN or +inf log-weight (a broken likelihood) is weight 0, not a NaN that spreads.
    const auto broken = normaliseLogWeights({std::nan(""), -1.0, kInf, -1.0}, n_eff);
    expectDistribution(broken, n_eff);
    EXPECT_DOUBLE_EQ(broken[0], 0.0);
    EXPECT_DOUBLE_EQ(broken[2], 0.0);
    EXPECT_DOUBLE_EQ(broken[1], 0.5);

    const auto none = normaliseLogWeights({-kInf, std::nan(""), -kInf}, n_eff);
    expectDistribution(none, n_eff);  // uniform: nothing tells the particles apart
    for (double w : none) EXPECT_NEAR(w, 1.0 / 3.0, 1e-15);
}
