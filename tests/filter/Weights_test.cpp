#include <rbpf/filter/Random.h>
#include <rbpf/filter/Weights.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <vector>

using namespace rbpf::filter;

TEST(Weights, NormalisedWeightsSumToOneAndNeffIsBounded) {
    Random rng(5);
    for (int trial = 0; trial < 200; ++trial) {
        const std::size_t n = 1 + rng.below(50);
        std::vector<double> l(n);
        const double spread = trial < 100 ? 1.0 : 300.0;
        for (auto& v : l) v = spread * rng.normal() - 1e4;
        double n_eff = 0;
        const auto w = normaliseLogWeights(l, n_eff);
        EXPECT_NEAR(std::accumulate(w.begin(), w.end(), 0.0), 1.0, 1e-12);
        EXPECT_GE(n_eff, 1.0);
        EXPECT_LE(n_eff, static_cast<double>(n));
    }
    double n_eff = 0;
    normaliseLogWeights(std::vector<double>(7, -3.0), n_eff);
    EXPECT_DOUBLE_EQ(n_eff, 7.0);
    const auto w = normaliseLogWeights({0.0, -std::numeric_limits<double>::infinity(), 0.0}, n_eff);
    EXPECT_DOUBLE_EQ(w[1], 0.0);
    EXPECT_DOUBLE_EQ(n_eff, 2.0);
}

TEST(Weights, SystematicResamplingKeepsNAndCopiesFloorOrCeil) {
    Random rng(11);
    for (int trial = 0; trial < 300; ++trial) {
        const std::size_t n = 1 + rng.below(60);
        std::vector<double> l(n);
        for (auto& v : l) v = 3.0 * rng.normal();
        if (trial % 3 == 0) l[rng.below(n)] = -std::numeric_limits<double>::infinity();
        double n_eff = 0;
        const auto w = normaliseLogWeights(l, n_eff);
        const auto idx = systematicIndices(w, rng);
        ASSERT_EQ(idx.size(), n);
        std::vector<std::size_t> count(n, 0);
        for (std::size_t j = 0; j < n; ++j) {
            ASSERT_LT(idx[j], n);
            if (j) {
                EXPECT_LE(idx[j - 1], idx[j]);
            }
            ++count[idx[j]];
        }
        for (std::size_t i = 0; i < n; ++i) {
            const double nw = static_cast<double>(n) * w[i];
            EXPECT_GE(static_cast<double>(count[i]), std::floor(nw - 1e-9)) << "i=" << i;
            EXPECT_LE(static_cast<double>(count[i]), std::ceil(nw + 1e-9)) << "i=" << i;
            if (w[i] == 0.0) {
                EXPECT_EQ(count[i], 0u);
            }
        }
    }
}

namespace {

/// CESS(gamma) / N computed directly from its definition, for checking the search.
double cessFraction(const std::vector<double>& prev, const std::vector<double>& inc, double g) {
    double n_eff = 0.0;
    const std::vector<double> w = normaliseLogWeights(prev, n_eff);
    double s1 = 0.0, s2 = 0.0;
    for (std::size_t i = 0; i < w.size(); ++i) {
        s1 += w[i] * std::exp(g * inc[i]);
        s2 += w[i] * std::exp(2.0 * g * inc[i]);
    }
    return s1 * s1 / s2;
}

}  // namespace

TEST(Weights, CessTemperingMeetsItsTargetWhereTheFullIncrementWouldCollapse) {
    // Two hypotheses, equally good so far; the scan favours one by 40 nats (a typical gap
    // between two poses one cell apart on a sharp likelihood field): untempered, N_eff
    // collapses to the half that won.
    const std::vector<double> prev(10, 0.0);
    std::vector<double> inc(10, -40.0);
    for (std::size_t i = 0; i < 5; ++i) inc[i] = 0.0;
    EXPECT_NEAR(cessFraction(prev, inc, 1.0), 0.5, 1e-9);
    const double g = cessTemperingExponent(prev, inc, 0.9);
    EXPECT_GT(g, 0.0);
    EXPECT_LT(g, 0.1);
    EXPECT_NEAR(cessFraction(prev, inc, g), 0.9, 1e-3);
    EXPECT_GE(cessFraction(prev, inc, g), 0.9);
    // Tempered, the loser keeps weight: N_eff stays above 0.9 N.
    std::vector<double> l(10);
    for (std::size_t i = 0; i < 10; ++i) l[i] = prev[i] + g * inc[i];
    double n_eff = 0.0;
    normaliseLogWeights(l, n_eff);
    EXPECT_GE(n_eff, 9.0 - 1e-2);
}

TEST(Weights, CessTemperingLeavesMildIncrementsAndItsLimitsAlone) {
    Random rng(11);
    std::vector<double> prev(30), mild(30), sharp(30);
    for (std::size_t i = 0; i < 30; ++i) {
        prev[i] = rng.normal();
        mild[i] = 0.01 * rng.normal();
        sharp[i] = 50.0 * rng.normal();
    }
    EXPECT_DOUBLE_EQ(cessTemperingExponent(prev, mild, 0.9), 1.0);
    EXPECT_DOUBLE_EQ(cessTemperingExponent(prev, sharp, 0.0), 1.0);  // off
    EXPECT_DOUBLE_EQ(cessTemperingExponent(prev, sharp, 1.0), 0.0);
    // Equal increments change nothing whatever their size: no tempering needed.
    EXPECT_DOUBLE_EQ(cessTemperingExponent(prev, std::vector<double>(30, -1e6), 0.9), 1.0);
    // Sharper increments need a smaller exponent for the same target.
    const double g9 = cessTemperingExponent(prev, sharp, 0.9);
    const double g5 = cessTemperingExponent(prev, sharp, 0.5);
    EXPECT_LT(g9, g5);
    EXPECT_GE(cessFraction(prev, sharp, g9), 0.9 - 1e-9);
    EXPECT_GE(cessFraction(prev, sharp, g5), 0.5 - 1e-9);
    EXPECT_LT(cessFraction(prev, sharp, std::min(1.0, g5 + 2e-3)), 0.5);
}

TEST(Weights, CessTemperingIgnoresNonFiniteIncrements) {
    // A particle whose increment is -inf (its scan fell outside its map's support) keeps
    // weight 0 at any exponent; the others decide it.
    const double ninf = -std::numeric_limits<double>::infinity();
    const std::vector<double> prev(4, 0.0);
    EXPECT_DOUBLE_EQ(cessTemperingExponent(prev, {0.0, 0.0, 0.0, ninf}, 0.9), 1.0);
    const double g = cessTemperingExponent(prev, {0.0, -30.0, 0.0, ninf}, 0.9);
    EXPECT_GT(g, 0.0);
    EXPECT_LT(g, 1.0);
    EXPECT_NEAR(cessFraction({0.0, 0.0, 0.0}, {0.0, -30.0, 0.0}, g), 0.9, 1e-3);
}
