#include <rbpf/annealed_ga/GaOperators.h>

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace rbpf::annealed_ga {
namespace {

// Target of every particle: a two-component mixture in x (the 1-D posterior under test) times
// narrow Gaussians in y and theta.
double logMix(double x, double w1, double m1, double s1, double m2, double s2) {
    const auto n = [](double v, double m, double s) {
        return std::exp(-0.5 * (v - m) * (v - m) / (s * s)) / (s * std::sqrt(2 * M_PI));
    };
    return std::log(w1 * n(x, m1, s1) + (1 - w1) * n(x, m2, s2));
}
double logTarget(const Pose2& p) {
    return logMix(p.x, 0.3, -1.0, 0.3, 1.5, 0.5) - 0.5 * p.y * p.y / 0.04 -
           0.5 * p.theta * p.theta / 0.01;
}
double mixCdf(double x, double w1, double m1, double s1, double m2, double s2) {
    const auto c = [](double v, double m, double s) {
        return 0.5 * std::erfc(-(v - m) / (s * std::sqrt(2.0)));
    };
    return w1 * c(x, m1, s1) + (1 - w1) * c(x, m2, s2);
}

/// Chi-square of the pooled x histogram against a mixture's bin probabilities.
double chiSquare(const std::vector<double>& xs, double w1, double m1, double s1, double m2,
                 double s2, int bins, double lo, double hi) {
    std::vector<double> count(bins + 2, 0.0);
    for (double x : xs) {
        const int b = x < lo    ? 0
                      : x >= hi ? bins + 1
                                : 1 + static_cast<int>((x - lo) / (hi - lo) * bins);
        count[b] += 1.0;
    }
    double chi = 0.0;
    for (int b = 0; b < bins + 2; ++b) {
        const double a = b == 0 ? -1e9 : lo + (b - 1) * (hi - lo) / bins;
        const double z = b == bins + 1 ? 1e9 : lo + b * (hi - lo) / bins;
        const double e =
            xs.size() * (mixCdf(z, w1, m1, s1, m2, s2) - mixCdf(a, w1, m1, s1, m2, s2));
        chi += (count[b] - e) * (count[b] - e) / e;
    }
    return chi;
}

TEST(MoveSweep, KeepsAKnownTargetInvariant) {
    // Mode S's kernel (DE-MC + mutation, SP attempt rates, E30 acceptance) started from exact
    // samples of the target must keep producing the target: the x histogram pooled over sweeps
    // matches the exact mixture. The chains are correlated, so the bound allows for an
    // effective sample size below the nominal one; a wrong target is rejected by far.
    filter::Random rng(99);
    constexpr std::size_t kN = 30;
    std::vector<Pose2> xs(kN);
    std::vector<double> lt(kN);
    for (std::size_t i = 0; i < kN; ++i) {
        const bool first = rng.uniform() < 0.3;
        xs[i] = {first ? rng.normal(-1.0, 0.3) : rng.normal(1.5, 0.5), rng.normal(0, 0.2),
                 rng.normal(0, 0.1)};
        lt[i] = logTarget(xs[i]);
    }
    Eigen::Matrix3d cov = Eigen::Vector3d(0.6 * 0.6, 0.2 * 0.2, 0.1 * 0.1).asDiagonal();
    const std::vector<PoseGaussian> mut(kN, PoseGaussian(Pose2{}, cov));
    MoveSweepParams mp;
    mp.jitter = 0.05;
    std::vector<double> pooled;
    std::size_t proposals = 0, accepts = 0;
    for (int sweep = 0; sweep < 3000; ++sweep) {
        const SweepResult r = moveSweep(
            xs, lt, mut, [](std::size_t, const Pose2& x) { return logTarget(x); }, mp, rng);
        proposals += r.de_proposals + r.mutation_proposals;
        accepts += r.de_accepts + r.mutation_accepts;
        for (std::size_t i = 0; i < kN; ++i) ASSERT_DOUBLE_EQ(lt[i], logTarget(xs[i]));
        if (sweep % 10 == 9)
            for (const Pose2& x : xs) pooled.push_back(x.x);
    }
    constexpr int kBins = 16;
    const double chi = chiSquare(pooled, 0.3, -1.0, 0.3, 1.5, 0.5, kBins, -2.0, 3.0);
    const double chi_wrong = chiSquare(pooled, 0.5, -1.0, 0.3, 1.5, 0.5, kBins, -2.0, 3.0);
    std::printf(
        "%zu samples, %zu proposals, %zu accepted; chi2 %.1f (df %d), vs a wrong "
        "target %.1f\n",
        pooled.size(), proposals, accepts, chi, kBins + 1, chi_wrong);
    EXPECT_GT(accepts, proposals / 20);
    // df = 17; with an effective sample size a few times smaller than 9000 the statistic
    // scales by that factor: 4 x the 99.9 % point (40.8) bounds it.
    EXPECT_LT(chi, 160.0);
    EXPECT_GT(chi_wrong, 1000.0);
}

TEST(MoveSweep, UniformFitnessSkips) {
    filter::Random rng(1);
    std::vector<Pose2> xs(5, Pose2{0, 0, 0});
    std::vector<double> lt(5, -1.0);
    const std::vector<PoseGaussian> mut(5, PoseGaussian(Pose2{}, Eigen::Matrix3d::Identity()));
    const SweepResult r = moveSweep(
        xs, lt, mut, [](std::size_t, const Pose2&) { return -1.0; }, MoveSweepParams{}, rng);
    EXPECT_TRUE(r.skipped);
    EXPECT_EQ(r.de_proposals + r.mutation_proposals, 0u);
}

}  // namespace
}  // namespace rbpf::annealed_ga
