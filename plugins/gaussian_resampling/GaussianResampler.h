#pragma once

// The paper's baseline "literature [11]": resampling that disperses the selected copies with a
// Gaussian kernel, implemented as a regularized particle filter (ALGORITHM.md E31-E32).

#include <rbpf/core/Pose2.h>
#include <rbpf/filter/Proposal.h>

#include <Eigen/Core>

#include <cstddef>
#include <vector>

namespace rbpf::gaussian_resampling {

/// E32: the optimal Gaussian-kernel bandwidth h = (4 / (N (d + 2)))^(1 / (d + 4)) for N
/// particles in d dimensions (N = 30, d = 3: h ~= 0.596). N >= 1, d >= 1.
double kernelBandwidth(std::size_t n, int d = 3);

/// Weighted mean and covariance of a set of poses: x, y as usual, theta about the circular
/// mean atan2(sum w sin, sum w cos), deviations wrapped to (-pi, pi]. `weights` are normalised
/// (sum 1) and as many as `poses`.
struct PoseMoments {
    Pose2 mean;
    Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();  ///< (x, y, theta), m^2 / rad^2
};
PoseMoments weightedMoments(const std::vector<Pose2>& poses, const std::vector<double>& weights);

/// A factor D with D D^T = S for a symmetric positive semi-definite S (negative eigenvalues
/// from rounding are treated as 0), so singular covariances are fine.
Eigen::Matrix3d covarianceFactor(const Eigen::Matrix3d& s);

/// x + h D xi, xi ~ N(0, I), in world coordinates, theta wrapped (E31).
Pose2 disperse(const Pose2& x, const Eigen::Matrix3d& h_d, filter::Random& rng);

struct GaussianResamplerParams {
    double beta = 0.5;             ///< act when N_eff < beta N (E16)
    double bandwidth_scale = 1.0;  ///< multiplies the E32 bandwidth; 0 = plain resampling
    bool disperse_all = true;      ///< false: the first copy of each parent keeps its pose
};

/// When N_eff < beta N: systematic selection of parents, then each copy is moved by the E31
/// kernel with the weighted covariance of the pre-resampling particles. A child keeps its
/// parent's map, path and ancestor; every log-weight becomes 0 (weights 1/N). Moved particles
/// get origin Mutation (counted in the step's diagnostic "mutations"), unmoved copies Copy.
class GaussianResampler : public filter::Resampler {
   public:
    explicit GaussianResampler(const GaussianResamplerParams& params) : p_(params) {}
    void resample(const filter::StepContext& ctx, std::vector<filter::Particle>& particles,
                  const std::vector<double>& weights, double n_eff, filter::Random& rng,
                  filter::StepStats& stats) override;
    const GaussianResamplerParams& params() const { return p_; }

   private:
    GaussianResamplerParams p_;
};

}  // namespace rbpf::gaussian_resampling
