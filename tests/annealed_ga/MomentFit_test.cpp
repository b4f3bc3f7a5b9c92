// fitMoments over a proposal's lattice (E6-E7): the moments of the lattice's poses, taken in
// PoseLattice::poses()'s order, with each heading's sine and cosine found once.
#include <rbpf/annealed_ga/PoseGaussian.h>
#include <rbpf/core/Errors.h>
#include <rbpf/filter/LikelihoodField.h>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

namespace rbpf::annealed_ga {
namespace {

TEST(MomentFit, TheLatticesMomentsAreThoseOfItsPosesInOrder) {
    // Three x, four y and five headings, across the +-pi seam, with scores that differ for
    // every pose and a few that are not finite.
    const filter::PoseLattice lattice{
        {-0.4, 0.1, 0.7}, {2.0, 2.3, 2.5, 3.1}, {3.0, 3.1, -3.1, -3.0, 2.9}};
    const std::vector<Pose2> poses = lattice.poses();
    ASSERT_EQ(poses.size(), 60u);
    std::vector<double> g(poses.size());
    for (std::size_t j = 0; j < g.size(); ++j)
        g[j] = -0.5 * std::pow(poses[j].x - 0.2, 2) / 0.09 -
               0.5 * std::pow(poses[j].y - 2.4, 2) / 0.16 -
               0.5 * std::pow(wrapAngle(poses[j].theta - 3.12), 2) / 0.01 + 0.01 * j;
    g[7] = -std::numeric_limits<double>::infinity();
    g[31] = std::nan("");
    const Eigen::Matrix3d floor = Eigen::Vector3d(1e-6, 2e-6, 3e-8).asDiagonal();
    const MomentFit fit = fitMoments(lattice, g, floor);
    ASSERT_TRUE(fit.ok);

    // E7 pose by pose.
    double g_max = -std::numeric_limits<double>::infinity();
    for (const double v : g)
        if (std::isfinite(v)) g_max = std::max(g_max, v);
    double sw = 0, sx = 0, sy = 0, ss = 0, sc = 0;
    std::vector<double> w(poses.size(), 0.0);
    for (std::size_t j = 0; j < poses.size(); ++j) {
        if (!std::isfinite(g[j])) continue;
        w[j] = std::exp(g[j] - g_max);
        sw += w[j];
        sx += w[j] * poses[j].x;
        sy += w[j] * poses[j].y;
        ss += w[j] * std::sin(poses[j].theta);
        sc += w[j] * std::cos(poses[j].theta);
    }
    const Pose2 mean{sx / sw, sy / sw, std::atan2(ss, sc)};
    Eigen::Matrix3d c = Eigen::Matrix3d::Zero();
    for (std::size_t j = 0; j < poses.size(); ++j) {
        const Eigen::Vector3d d(poses[j].x - mean.x, poses[j].y - mean.y,
                                wrapAngle(poses[j].theta - mean.theta));
        c += w[j] * d * d.transpose();
    }
    const Eigen::Matrix3d cov = c / sw + floor;

    EXPECT_DOUBLE_EQ(fit.mean.x, mean.x);
    EXPECT_DOUBLE_EQ(fit.mean.y, mean.y);
    EXPECT_DOUBLE_EQ(fit.mean.theta, mean.theta);
    for (int r = 0; r < 3; ++r)
        for (int k = 0; k < 3; ++k) EXPECT_DOUBLE_EQ(fit.cov(r, k), cov(r, k)) << r << "," << k;
    EXPECT_DOUBLE_EQ(fit.log_sum, g_max + std::log(sw));
    // The heading's mean is near the seam, not the arithmetic mean of the angles.
    EXPECT_GT(std::abs(fit.mean.theta), 3.0);
    // Scores that are not one per pose are refused.
    EXPECT_THROW(fitMoments(lattice, std::vector<double>(59, 0.0), floor), RuntimeError);
}

}  // namespace
}  // namespace rbpf::annealed_ga
