#include <rbpf/filter/Random.h>
#include <rbpf/filter/Weights.h>

#include <gtest/gtest.h>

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
