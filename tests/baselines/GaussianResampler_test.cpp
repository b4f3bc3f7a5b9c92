// The gaussian-resampling baseline: E31-E32 kernel, moments and resampling invariants.
#include <GaussianResampler.h>
#include <GaussianResamplingFilter.h>

#include <rbpf/core/Errors.h>
#include <rbpf/filter/RbpfParams.h>
#include <rbpf/filter/Weights.h>

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <vector>

namespace gr = rbpf::gaussian_resampling;
using rbpf::Pose2;
using rbpf::filter::Particle;
using rbpf::filter::ParticleOrigin;
using rbpf::filter::Random;
using rbpf::filter::StepContext;
using rbpf::filter::StepStats;

namespace {

constexpr double kPi = 3.14159265358979323846;

/// Sample mean/covariance of (x, y, theta) with theta deviations about `theta0`, wrapped.
Eigen::Matrix3d sampleCov(const std::vector<Pose2>& ps, const Pose2& mean) {
    Eigen::Matrix3d c = Eigen::Matrix3d::Zero();
    for (const auto& p : ps) {
        const Eigen::Vector3d d(p.x - mean.x, p.y - mean.y, rbpf::wrapAngle(p.theta - mean.theta));
        c += d * d.transpose();
    }
    return c / static_cast<double>(ps.size());
}

/// N particles whose maps each hold one distinct marked cell, poses and log-weights given.
std::vector<Particle> markedParticles(const std::vector<Pose2>& poses,
                                      const std::vector<double>& log_w) {
    std::vector<Particle> ps(poses.size(), Particle(0.05));
    for (std::size_t i = 0; i < ps.size(); ++i) {
        ps[i].pose = ps[i].prev_pose = poses[i];
        ps[i].log_weight = log_w[i];
        ps[i].ancestor = i;
        ps[i].map.addLogOdds(static_cast<int>(10 * i), 0, 1.0, 3.5);
    }
    return ps;
}

}  // namespace

TEST(KernelBandwidth, MatchesE32) {
    EXPECT_NEAR(gr::kernelBandwidth(30), 0.5959, 1e-4);  // (4/150)^(1/7), "h ~= 0.60"
    EXPECT_NEAR(gr::kernelBandwidth(30), std::pow(4.0 / (5.0 * 30.0), 1.0 / 7.0), 1e-12);
    EXPECT_NEAR(gr::kernelBandwidth(1), std::pow(0.8, 1.0 / 7.0), 1e-12);
    EXPECT_GT(gr::kernelBandwidth(10), gr::kernelBandwidth(100));  // shrinks with N
    EXPECT_NEAR(gr::kernelBandwidth(50, 1), std::pow(4.0 / 150.0, 0.2), 1e-12);
}

TEST(WeightedMoments, WeightedMeanAndCovariance) {
    const std::vector<Pose2> ps = {{0, 0, 0}, {2, 0, 0}, {0, 4, 0.2}};
    const std::vector<double> w = {0.5, 0.25, 0.25};
    const auto m = gr::weightedMoments(ps, w);
    EXPECT_NEAR(m.mean.x, 0.5, 1e-12);
    EXPECT_NEAR(m.mean.y, 1.0, 1e-12);
    // var x = 0.5*0.25 + 0.25*2.25 + 0.25*0.25 = 0.75; cov xy = 0.5*0.5 + 0.25*(-1.5) + 0.25*(-1.5)
    EXPECT_NEAR(m.cov(0, 0), 0.75, 1e-12);
    EXPECT_NEAR(m.cov(0, 1), 0.5 * 0.5 - 0.25 * 1.5 - 0.25 * 1.5, 1e-12);
    EXPECT_NEAR(m.cov(1, 1), 0.5 * 1.0 + 0.25 * 1.0 + 0.25 * 9.0, 1e-12);
    EXPECT_NEAR(m.cov(1, 0), m.cov(0, 1), 1e-15);
}

TEST(WeightedMoments, AnglesAboutTheCircularMeanAcrossPi) {
    // Headings straddling +-pi: a raw mean would be ~0 with a huge variance.
    const std::vector<Pose2> ps = {
        {0, 0, kPi - 0.1}, {0, 0, -kPi + 0.1}, {0, 0, kPi - 0.05}, {0, 0, -kPi + 0.05}};
    const std::vector<double> w(4, 0.25);
    const auto m = gr::weightedMoments(ps, w);
    EXPECT_NEAR(std::fabs(m.mean.theta), kPi, 1e-9);
    EXPECT_NEAR(m.cov(2, 2), (0.01 + 0.01 + 0.0025 + 0.0025) / 4.0, 1e-12);
}

TEST(CovarianceFactor, ReproducesTheCovarianceEvenWhenSingular) {
    Eigen::Matrix3d s;
    s << 0.04, 0.01, 0.0, 0.01, 0.09, 0.0, 0.0, 0.0, 0.0;  // no heading spread: singular
    const Eigen::Matrix3d d = gr::covarianceFactor(s);
    EXPECT_LT((d * d.transpose() - s).norm(), 1e-12);
    EXPECT_TRUE(d.allFinite());
}

TEST(Disperse, SampleCovarianceIsHSquaredS) {
    Eigen::Matrix3d s;
    s << 0.04, 0.012, 0.003, 0.012, 0.09, -0.004, 0.003, -0.004, 0.01;
    const double h = gr::kernelBandwidth(30);
    const Eigen::Matrix3d hd = h * gr::covarianceFactor(s);
    Random rng(42);
    const Pose2 x{1.0, -2.0, kPi - 0.02};  // the kernel must wrap theta across pi
    std::vector<Pose2> out;
    const int n = 40000;
    for (int i = 0; i < n; ++i) out.push_back(gr::disperse(x, hd, rng));
    for (const auto& p : out) EXPECT_LE(std::fabs(p.theta), kPi);
    const Eigen::Matrix3d c = sampleCov(out, x);
    const Eigen::Matrix3d expected = h * h * s;
    for (int r = 0; r < 3; ++r)
        for (int k = 0; k < 3; ++k)
            EXPECT_NEAR(c(r, k), expected(r, k), 0.03 * std::sqrt(expected(r, r) * expected(k, k)))
                << "entry (" << r << ", " << k << ")";
    double mx = 0, my = 0;
    for (const auto& p : out) {
        mx += p.x / n;
        my += p.y / n;
    }
    EXPECT_NEAR(mx, x.x, 0.005);
    EXPECT_NEAR(my, x.y, 0.005);
}

TEST(GaussianResampler, DoesNothingAboveTheThreshold) {
    auto ps = markedParticles({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}}, {0, 0, 0, 0});
    const std::vector<double> w(4, 0.25);
    gr::GaussianResampler r({0.5, 1.0, true});
    Random rng(1);
    StepStats stats;
    r.resample(StepContext{}, ps, w, 4.0, rng, stats);
    EXPECT_FALSE(stats.resampled);
    for (std::size_t i = 0; i < 4; ++i) {
        EXPECT_EQ(ps[i].pose.x, static_cast<double>(i));
        EXPECT_EQ(ps[i].origin, ParticleOrigin::Proposal);
    }
}

TEST(GaussianResampler, KeepsNAndInheritsTheParentsMap) {
    const std::size_t n = 30;
    std::vector<Pose2> poses;
    std::vector<double> log_w;
    for (std::size_t i = 0; i < n; ++i) {
        poses.push_back({0.1 * i, -0.05 * i, rbpf::wrapAngle(3.0 + 0.02 * i)});
        log_w.push_back(i % 3 == 0 ? 0.0 : -5.0);  // a third carry almost all the weight
    }
    auto ps = markedParticles(poses, log_w);
    const auto before = ps;
    double n_eff = 0;
    const auto w = rbpf::filter::normaliseLogWeights(log_w, n_eff);
    ASSERT_LT(n_eff, 0.5 * n);
    const double sigma_x =
        gr::kernelBandwidth(n) * std::sqrt(gr::weightedMoments(poses, w).cov(0, 0));
    gr::GaussianResampler r({0.5, 1.0, true});
    Random rng(7);
    StepStats stats;
    r.resample(StepContext{}, ps, w, n_eff, rng, stats);

    ASSERT_EQ(ps.size(), n);
    EXPECT_TRUE(stats.resampled);
    EXPECT_EQ(stats.diagnostic("mutations"), static_cast<double>(n));
    std::set<std::size_t> parents;
    for (std::size_t j = 0; j < n; ++j) {
        const std::size_t a = ps[j].ancestor;
        ASSERT_LT(a, n);
        parents.insert(a);
        EXPECT_EQ(ps[j].log_weight, 0.0);
        EXPECT_EQ(ps[j].origin, ParticleOrigin::Mutation);
        // The map is the parent's own (its marked cell, shared tile), not another's.
        EXPECT_TRUE(ps[j].map.occupied(static_cast<int>(10 * a), 0)) << j;
        EXPECT_TRUE(ps[j].map.sharesTileWith(before[a].map, static_cast<int>(10 * a), 0));
        for (std::size_t other = 0; other < n; ++other)
            if (other != a) {
                EXPECT_FALSE(ps[j].map.occupied(static_cast<int>(10 * other), 0));
            }
        // Moved, but near the parent: within 6 sigma of the kernel.
        EXPECT_NE(ps[j].pose.x, before[a].pose.x);
        EXPECT_LT(std::fabs(ps[j].pose.x - before[a].pose.x), 6 * sigma_x);
        EXPECT_EQ(ps[j].prev_pose.x, before[a].prev_pose.x);
    }
    for (std::size_t a : parents) EXPECT_EQ(a % 3, 0u) << "light particles are not selected";
}

TEST(GaussianResampler, DuplicatesModeKeepsOneCopyOfEachParent) {
    std::vector<Pose2> poses;
    std::vector<double> log_w;
    for (std::size_t i = 0; i < 10; ++i) {
        poses.push_back({static_cast<double>(i), 0, 0});
        log_w.push_back(i < 2 ? 0.0 : -20.0);
    }
    auto ps = markedParticles(poses, log_w);
    double n_eff = 0;
    const auto w = rbpf::filter::normaliseLogWeights(log_w, n_eff);
    gr::GaussianResampler r({0.5, 1.0, false});
    Random rng(3);
    StepStats stats;
    r.resample(StepContext{}, ps, w, n_eff, rng, stats);
    std::size_t kept = 0;
    for (const auto& p : ps)
        if (p.pose.x == static_cast<double>(p.ancestor)) ++kept;
    EXPECT_EQ(kept, 2u);  // one unmoved copy of each of the two parents
    EXPECT_EQ(stats.diagnostic("mutations"), 8.0);
}

TEST(GaussianResampler, ZeroScaleIsPlainSystematicResampling) {
    std::vector<Pose2> poses = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}};
    auto ps = markedParticles(poses, {0.0, -10.0, -10.0, -10.0});
    double n_eff = 0;
    const auto w = rbpf::filter::normaliseLogWeights({0.0, -10.0, -10.0, -10.0}, n_eff);
    gr::GaussianResampler r({0.5, 0.0, true});
    Random rng(3);
    StepStats stats;
    r.resample(StepContext{}, ps, w, n_eff, rng, stats);
    EXPECT_TRUE(stats.resampled);
    EXPECT_EQ(stats.diagnostic("mutations"), 0.0);
    for (const auto& p : ps) EXPECT_EQ(p.pose.x, 0.0);
}

TEST(GaussianResamplingFilter, DeclaresItsParametersAndBuilds) {
    const auto specs = gr::gaussianResamplingParams();
    EXPECT_EQ(specs.size(), rbpf::filter::rbpfCommonParams().size() + 2);
    rbpf::filter::EngineConfig cfg;
    cfg.particles = 5;
    cfg.params = rbpf::ParamSet(specs);
    cfg.params.setFromText("bandwidth_scale", "2", "filter.params.bandwidth_scale");
    EXPECT_THROW(cfg.params.setFromText("disperse", "some", "filter.params.disperse"),
                 rbpf::ConfigError);
    EXPECT_NE(gr::makeGaussianResamplingEngine(cfg), nullptr);
    cfg.params.setFromText("lf_z_hit", "0", "filter.params.lf_z_hit");
    cfg.params.setFromText("lf_z_random", "0", "filter.params.lf_z_random");
    EXPECT_THROW(gr::makeGaussianResamplingEngine(cfg), rbpf::ConfigError);
}
