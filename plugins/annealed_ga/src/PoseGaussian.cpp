#include <rbpf/annealed_ga/PoseGaussian.h>
#include <rbpf/core/Errors.h>
#include <rbpf/filter/LikelihoodField.h>

#include <Eigen/Cholesky>

#include <cmath>
#include <limits>
#include <string>

namespace rbpf::annealed_ga {

double logSumExp(double a, double b) {
    if (a == -std::numeric_limits<double>::infinity()) return b;
    if (b == -std::numeric_limits<double>::infinity()) return a;
    // ALGORITHM.md §0: LSE(a, b) = max + log(1 + e^{-|a - b|}).
    return std::max(a, b) + std::log1p(std::exp(-std::fabs(a - b)));
}

PoseGaussian::PoseGaussian(const Pose2& mean, const Eigen::Matrix3d& cov) : mean_(mean), cov_(cov) {
    const Eigen::LLT<Eigen::Matrix3d> llt(cov_);
    if (llt.info() != Eigen::Success || !cov_.allFinite()) return;
    chol_ = llt.matrixL();
    const double log_det =
        2.0 * (std::log(chol_(0, 0)) + std::log(chol_(1, 1)) + std::log(chol_(2, 2)));
    constexpr double kLog2Pi = 1.8378770664093453;
    log_norm_ = -1.5 * kLog2Pi - 0.5 * log_det;
    valid_ = std::isfinite(log_norm_);
}

double PoseGaussian::logDensity(const Pose2& x) const {
    const Eigen::Vector3d d(x.x - mean_.x, x.y - mean_.y, wrapAngle(x.theta - mean_.theta));
    // Mahalanobis term through the Cholesky factor: |L^{-1} d|^2.
    const Eigen::Vector3d z = chol_.triangularView<Eigen::Lower>().solve(d);
    return log_norm_ - 0.5 * z.squaredNorm();
}

Eigen::Vector3d PoseGaussian::sampleOffset(filter::Random& rng) const {
    Eigen::Vector3d xi;
    xi(0) = rng.normal();
    xi(1) = rng.normal();
    xi(2) = rng.normal();
    return chol_ * xi;
}

Pose2 PoseGaussian::sample(filter::Random& rng) const {
    const Eigen::Vector3d e = sampleOffset(rng);
    return {mean_.x + e(0), mean_.y + e(1), wrapAngle(mean_.theta + e(2))};
}

MomentFit fitMoments(const filter::PoseLattice& lattice, const std::vector<double>& g,
                     const Eigen::Matrix3d& floor) {
    if (g.size() != lattice.size())
        throw RuntimeError("fitMoments: " + std::to_string(g.size()) + " scores for " +
                           std::to_string(lattice.size()) + " poses");
    MomentFit fit;
    double g_max = -std::numeric_limits<double>::infinity();
    for (double v : g)
        if (std::isfinite(v)) g_max = std::max(g_max, v);
    if (!std::isfinite(g_max)) return fit;
    // The lattice's poses in poses()'s order: x, then y, then theta fastest. Each heading's sine
    // and cosine is found once.
    const std::size_t ny = lattice.y.size(), nt = lattice.theta.size();
    const auto pose = [&](std::size_t j) {
        return Pose2{lattice.x[j / (ny * nt)], lattice.y[(j / nt) % ny], lattice.theta[j % nt]};
    };
    std::vector<double> sin_t(nt), cos_t(nt);
    for (std::size_t k = 0; k < nt; ++k) {
        sin_t[k] = std::sin(lattice.theta[k]);
        cos_t[k] = std::cos(lattice.theta[k]);
    }
    // ALGORITHM.md E6-E7: omega_j = exp(g_j - g_max); circular mean of theta.
    double sw = 0.0, sx = 0.0, sy = 0.0, ss = 0.0, sc = 0.0;
    std::vector<double> w(lattice.size(), 0.0);
    for (std::size_t j = 0; j < w.size(); ++j) {
        if (!std::isfinite(g[j])) continue;
        const Pose2 x = pose(j);
        w[j] = std::exp(g[j] - g_max);
        sw += w[j];
        sx += w[j] * x.x;
        sy += w[j] * x.y;
        ss += w[j] * sin_t[j % nt];
        sc += w[j] * cos_t[j % nt];
    }
    fit.mean = {sx / sw, sy / sw, std::atan2(ss, sc)};
    Eigen::Matrix3d c = Eigen::Matrix3d::Zero();
    for (std::size_t j = 0; j < w.size(); ++j) {
        if (w[j] == 0.0) continue;
        const Pose2 x = pose(j);
        const Eigen::Vector3d d(x.x - fit.mean.x, x.y - fit.mean.y,
                                wrapAngle(x.theta - fit.mean.theta));
        c += w[j] * d * d.transpose();
    }
    fit.cov = c / sw + floor;
    fit.log_sum = g_max + std::log(sw);
    fit.ok = true;
    return fit;
}

}  // namespace rbpf::annealed_ga
