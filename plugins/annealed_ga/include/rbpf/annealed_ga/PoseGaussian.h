#pragma once

#include <rbpf/core/Pose2.h>
#include <rbpf/filter/Random.h>

#include <Eigen/Core>

#include <vector>

namespace rbpf::filter {
struct PoseLattice;
}

namespace rbpf::annealed_ga {

/// log(e^a + e^b) without overflow; -inf operands are handled (LSE of ALGORITHM.md §0).
double logSumExp(double a, double b);

/// A normalised Gaussian over (x, y, theta) in world coordinates, theta residuals wrapped.
/// Built only from an SPD covariance; valid() is false otherwise.
class PoseGaussian {
   public:
    PoseGaussian() = default;
    PoseGaussian(const Pose2& mean, const Eigen::Matrix3d& cov);

    bool valid() const { return valid_; }
    const Pose2& mean() const { return mean_; }
    const Eigen::Matrix3d& cov() const { return cov_; }
    /// log N(x; mean, cov), full normaliser (2 pi)^{-3/2} |cov|^{-1/2} (E10).
    double logDensity(const Pose2& x) const;
    /// mean + chol(cov) xi, theta wrapped (E9, c = 0).
    Pose2 sample(filter::Random& rng) const;
    /// A zero-mean draw of chol(cov) xi (for perturbations, E25).
    Eigen::Vector3d sampleOffset(filter::Random& rng) const;

   private:
    Pose2 mean_;
    Eigen::Matrix3d cov_ = Eigen::Matrix3d::Identity();
    Eigen::Matrix3d chol_ = Eigen::Matrix3d::Identity();  ///< lower factor
    double log_norm_ = 0.0;
    bool valid_ = false;
};

/// Weighted moments of the poses of a lattice (E7), g_j the score of its pose j in the order of
/// PoseLattice::poses(): weights exp(g_j - max g), the circular mean of theta, the wrapped
/// covariance plus `floor`. `log_sum` returns max g + log sum exp(g - max g) (log eta). Needs at
/// least one finite g.
struct MomentFit {
    Pose2 mean;
    Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
    double log_sum = 0.0;
    bool ok = false;
};
MomentFit fitMoments(const filter::PoseLattice& lattice, const std::vector<double>& g,
                     const Eigen::Matrix3d& floor);

}  // namespace rbpf::annealed_ga
