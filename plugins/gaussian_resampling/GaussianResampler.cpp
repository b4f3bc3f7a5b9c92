#include "GaussianResampler.h"

#include <rbpf/filter/Weights.h>

#include <Eigen/Eigenvalues>

#include <cmath>

namespace rbpf::gaussian_resampling {

double kernelBandwidth(std::size_t n, int d) {
    // ALGORITHM.md E32 (Musso, Oudjane & Le Gland 2001, Gaussian kernel).
    const double dd = static_cast<double>(d);
    return std::pow(4.0 / (static_cast<double>(n) * (dd + 2.0)), 1.0 / (dd + 4.0));
}

PoseMoments weightedMoments(const std::vector<Pose2>& poses, const std::vector<double>& weights) {
    PoseMoments m;
    double sx = 0.0, sy = 0.0, ss = 0.0, sc = 0.0;
    for (std::size_t i = 0; i < poses.size(); ++i) {
        sx += weights[i] * poses[i].x;
        sy += weights[i] * poses[i].y;
        ss += weights[i] * std::sin(poses[i].theta);
        sc += weights[i] * std::cos(poses[i].theta);
    }
    // Angles about the circular mean (E31): a raw mean of theta fails across +-pi.
    m.mean = {sx, sy, std::atan2(ss, sc)};
    for (std::size_t i = 0; i < poses.size(); ++i) {
        const Eigen::Vector3d dev(poses[i].x - m.mean.x, poses[i].y - m.mean.y,
                                  wrapAngle(poses[i].theta - m.mean.theta));
        m.cov += weights[i] * dev * dev.transpose();
    }
    return m;
}

Eigen::Matrix3d covarianceFactor(const Eigen::Matrix3d& s) {
    // An eigen-decomposition rather than Cholesky: a collapsed particle set gives a singular S.
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(0.5 * (s + s.transpose()));
    const Eigen::Vector3d root = eig.eigenvalues().cwiseMax(0.0).cwiseSqrt();
    return eig.eigenvectors() * root.asDiagonal();
}

Pose2 disperse(const Pose2& x, const Eigen::Matrix3d& h_d, filter::Random& rng) {
    const Eigen::Vector3d xi(rng.normal(), rng.normal(), rng.normal());
    const Eigen::Vector3d e = h_d * xi;
    return {x.x + e.x(), x.y + e.y(), wrapAngle(x.theta + e.z())};
}

void GaussianResampler::resample(const filter::StepContext& /*ctx*/,
                                 std::vector<filter::Particle>& particles,
                                 const std::vector<double>& weights, double n_eff,
                                 filter::Random& rng, filter::StepStats& stats) {
    const std::size_t n = particles.size();
    // ALGORITHM.md E16.
    if (!(n_eff < p_.beta * static_cast<double>(n))) return;

    std::vector<Pose2> poses(n);
    for (std::size_t i = 0; i < n; ++i) poses[i] = particles[i].pose;
    const PoseMoments moments = weightedMoments(poses, weights);
    const double h = p_.bandwidth_scale * kernelBandwidth(n, 3);
    const Eigen::Matrix3d h_d = h * covarianceFactor(moments.cov);

    const std::vector<std::size_t> idx = filter::systematicIndices(weights, rng);
    filter::SystematicResampler::applyIndices(particles, idx);  // copies share maps and paths

    std::size_t moved = 0;
    for (std::size_t j = 0; j < n; ++j) {
        // idx is non-decreasing: the first copy of a parent is where idx changes.
        const bool first_copy = j == 0 || idx[j] != idx[j - 1];
        if (h <= 0.0 || (!p_.disperse_all && first_copy)) continue;
        filter::Particle& q = particles[j];
        q.pose = disperse(q.pose, h_d, rng);  // E31; the map (without z_t) stays the parent's
        q.origin = filter::ParticleOrigin::Mutation;
        ++moved;
    }
    stats.resampled = true;
    stats.count("mutations", static_cast<double>(moved));  // particles dispersed
}

}  // namespace rbpf::gaussian_resampling
