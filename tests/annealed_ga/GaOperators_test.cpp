#include <rbpf/annealed_ga/GaOperators.h>
#include <rbpf/filter/Weights.h>

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace rbpf::annealed_ga {
namespace {

TEST(GaClasses, NonEmptyWheneverResamplingFires) {
    // Many random log-weight vectors (N 4..80, spreads 0.2..20): whenever E16 fires, E18 gives
    // a non-empty H holding the argmax and a non-empty L. The E17 form (1/N - sigma_w) would
    // give an empty L in every one of these cases.
    filter::Random rng(2024);
    int fired = 0, e17_low_nonempty = 0;
    for (int trial = 0; trial < 3000; ++trial) {
        const std::size_t n = 4 + rng.below(77);
        const double spread = 0.2 * std::pow(100.0, rng.uniform());
        std::vector<double> lw(n);
        for (double& l : lw) l = spread * rng.normal();
        double n_eff = 0.0;
        const std::vector<double> w = filter::normaliseLogWeights(lw, n_eff);
        if (!(n_eff < 0.5 * static_cast<double>(n))) continue;
        ++fired;
        const Classes c = classify(w, n_eff, 1.0, 0.5);
        ASSERT_FALSE(c.high.empty());
        ASSERT_FALSE(c.low.empty()) << "N " << n << " spread " << spread << " N_eff " << n_eff;
        EXPECT_EQ(c.high.size() + c.medium.size() + c.low.size(), n);
        const std::size_t best = std::max_element(w.begin(), w.end()) - w.begin();
        EXPECT_EQ(c.of[best], filter::WeightClass::High);
        const double sigma_w = std::sqrt(static_cast<double>(n) / n_eff - 1.0) / n;
        for (double v : w) e17_low_nonempty += v < 1.0 / n - sigma_w ? 1 : 0;
    }
    std::printf("resampling fired in %d of 3000 vectors\n", fired);
    EXPECT_GT(fired, 1000);
    EXPECT_EQ(e17_low_nonempty, 0);
}

TEST(GaClasses, ArgmaxIsHighEvenBelowTheThreshold) {
    const std::vector<double> w = {0.3, 0.3, 0.3, 0.05, 0.05};
    const Classes c = classify(w, 1.0 / (0.27 + 0.005), 1.0, 0.5);
    EXPECT_EQ(c.of[0], filter::WeightClass::High);
    EXPECT_EQ(c.low.size(), 2u);
}

TEST(GaCrossover, StaysNearPiAcrossTheCut) {
    const Pose2 low{0, 0, M_PI - 0.05}, high{1, 2, -M_PI + 0.05};
    for (int k = 0; k <= 20; ++k) {
        const double lambda = k / 20.0;
        const Pose2 c = crossover(low, high, lambda);
        EXPECT_GE(std::fabs(c.theta), M_PI - 0.05 - 1e-12) << "lambda " << lambda;
        EXPECT_NEAR(c.x, lambda, 1e-12);
        EXPECT_NEAR(c.y, 2 * lambda, 1e-12);
    }
    EXPECT_NEAR(crossover(low, high, 1.0).theta, high.theta, 1e-12);
    EXPECT_NEAR(crossover(low, high, 0.0).theta, low.theta, 1e-12);
}

TEST(GaRates, SrinivasPatnaik) {
    // E19/E20 with k1 = k3 = 1, k2 = k4 = 0.5.
    EXPECT_DOUBLE_EQ(crossoverRate(10.0, 10.0, 4.0, 1.0, 1.0), 0.0);  // the best never crosses
    EXPECT_DOUBLE_EQ(crossoverRate(4.0, 10.0, 4.0, 1.0, 1.0), 1.0);
    EXPECT_DOUBLE_EQ(crossoverRate(7.0, 10.0, 4.0, 1.0, 1.0), 0.5);
    EXPECT_DOUBLE_EQ(crossoverRate(1.0, 10.0, 4.0, 1.0, 1.0), 1.0);
    EXPECT_DOUBLE_EQ(mutationRate(7.0, 10.0, 4.0, 0.5, 0.5, 0.005), 0.25);
    EXPECT_DOUBLE_EQ(mutationRate(10.0, 10.0, 4.0, 0.5, 0.5, 0.005), 0.005);
    EXPECT_DOUBLE_EQ(mutationRate(2.0, 10.0, 4.0, 0.5, 0.5, 0.005), 0.5);
}

TEST(GaMetropolis, AcceptanceOfE30) {
    EXPECT_DOUBLE_EQ(logAcceptance(-1.0, 0.0, 0.5, 0.5), 0.0);
    EXPECT_NEAR(logAcceptance(0.0, -1.0, 0.5, 0.5), -1.0, 1e-12);
    EXPECT_NEAR(logAcceptance(0.0, 0.0, 0.5, 0.25), std::log(0.5), 1e-12);
    EXPECT_TRUE(std::isinf(logAcceptance(0.0, 0.0, 0.5, 0.0)));
}

}  // namespace
}  // namespace rbpf::annealed_ga
