// annealed-ga on degenerate input (issue 25, numerical robustness): a scan-match whose samples
// all agree gives a covariance that is only the floor, still a valid Gaussian, and none at all
// without a floor; a scan with every beam invalid moves the particles by odometry alone.
#include "Datasets.h"

#include <rbpf/annealed_ga/AnnealedGaFilter.h>
#include <rbpf/annealed_ga/PoseGaussian.h>
#include <rbpf/filter/LikelihoodField.h>
#include <rbpf/io/Source.h>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace rbpf::annealed_ga {
namespace {

TEST(DegenerateInput, AMatchWhoseSamplesAllAgreeHasTheFloorAsItsCovariance) {
    // Twelve poses at (1, 2, 0.3): one x, one y, the heading twelve times.
    const filter::PoseLattice same{{1.0}, {2.0}, std::vector<double>(12, 0.3)};
    const std::vector<double> g(12, -4.0);
    const Eigen::Matrix3d floor = Eigen::Vector3d(1e-6, 1e-6, 1e-8).asDiagonal();
    const MomentFit fit = fitMoments(same, g, floor);
    ASSERT_TRUE(fit.ok);
    EXPECT_NEAR((fit.cov - floor).norm(), 0.0, 1e-15);
    const PoseGaussian q(fit.mean, fit.cov);
    ASSERT_TRUE(q.valid());
    filter::Random rng(1);
    for (int i = 0; i < 100; ++i) {
        const Pose2 x = q.sample(rng);
        ASSERT_TRUE(std::isfinite(x.x) && std::isfinite(x.y) && std::isfinite(x.theta));
        ASSERT_TRUE(std::isfinite(q.logDensity(x)));
    }
    // Without a floor the covariance is singular: not a Gaussian to draw from (the proposal
    // then falls back to the motion model).
    EXPECT_FALSE(PoseGaussian(fit.mean, fitMoments(same, g, Eigen::Matrix3d::Zero()).cov).valid());
    // One finite score among non-finite ones is enough; none is not.
    std::vector<double> one(12, -std::numeric_limits<double>::infinity());
    one[4] = 0.0;
    EXPECT_TRUE(fitMoments(same, one, floor).ok);
    EXPECT_FALSE(fitMoments(same, std::vector<double>(12, std::nan("")), floor).ok);
}

TEST(DegenerateInput, EveryBeamInvalidMovesParticlesByOdometryAlone) {
    filter::EngineConfig config;
    config.particles = 6;
    config.seed = 2;
    config.params = ParamSet(annealedGaParamSpecs());
    auto engine = makeAnnealedGaEngine(config);
    auto source = io::openSource(rbpf::test::radish("aces.clf.gz"));
    for (int i = 0; i < 20; ++i) engine->process(*source->next());
    auto blind = *source->next();
    std::fill(blind.scan.valid.begin(), blind.scan.valid.end(), 0);
    const filter::StepStats s = engine->process(blind);
    EXPECT_TRUE(s.flags & filter::StepStats::kEmptyScan);
    const auto snap = engine->snapshot();
    double sum = 0.0;
    for (const auto& p : snap->particles) {
        ASSERT_TRUE(std::isfinite(p.pose.x) && std::isfinite(p.pose.y) && std::isfinite(p.weight));
        sum += p.weight;
    }
    EXPECT_NEAR(sum, 1.0, 1e-9);
    // And the next real scan is taken up again.
    const filter::StepStats next = engine->process(*source->next());
    EXPECT_FALSE(next.flags & filter::StepStats::kEmptyScan);
}

}  // namespace
}  // namespace rbpf::annealed_ga
