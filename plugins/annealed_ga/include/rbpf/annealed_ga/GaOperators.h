#pragma once

#include <rbpf/annealed_ga/PoseGaussian.h>
#include <rbpf/core/Pose2.h>
#include <rbpf/filter/Random.h>
#include <rbpf/filter/Snapshot.h>

#include <Eigen/Core>

#include <cstddef>
#include <functional>
#include <vector>

namespace rbpf::annealed_ga {

/// Weight classes of E18 over normalised weights.
struct Classes {
    std::vector<filter::WeightClass> of;  ///< per particle
    std::vector<std::size_t> high, medium, low;
};
/// E18: H = { N w >= 1 + k_H sqrt(N/N_eff - 1) }, L = { N w < c_L }, argmax always in H.
Classes classify(const std::vector<double>& weights, double n_eff, double k_high, double c_low);

/// Srinivas-Patnaik crossover rate E19 for the larger parent fitness `f_prime`, in [0, 1].
double crossoverRate(double f_prime, double f_max, double f_avg, double k1, double k3);
/// Srinivas-Patnaik mutation rate E20 for fitness `f`, floored at `floor`, in [0, 1].
double mutationRate(double f, double f_max, double f_avg, double k2, double k4, double floor);

/// E23: x_l + lambda (x_h - x_l), theta along the shortest arc; lambda in [0, 1].
Pose2 crossover(const Pose2& x_low, const Pose2& x_high, double lambda);
/// x moved by a world-frame offset (dx, dy, dtheta), theta wrapped (E25 with a world Sigma).
Pose2 perturb(const Pose2& x, const Eigen::Vector3d& offset);

/// E30: log of the MH acceptance min(1, tau* p* / (tau p)) for a symmetric proposal attempted
/// with state-dependent probability p; log_tau are log targets, p attempt probabilities.
double logAcceptance(double log_tau, double log_tau_star, double p, double p_star);

/// Options of the resample-move sweep (mode S, E28-E30).
struct MoveSweepParams {
    double gamma = 0.9716;      ///< DE-MC scale (E28)
    bool gamma_random = false;  ///< gamma ~ U(0.5, 1)
    double jitter = 0.005;      ///< b: e ~ N(0, b^2 I)
    double k1 = 1.0, k2 = 0.5, k3 = 1.0, k4 = 0.5;
    double rate_floor = 0.005;  ///< both attempt rates are at least this (keeps MH irreducible)
    double epsilon = 1e-9;      ///< no sweep when f_max - f_avg < epsilon
};

/// What a sweep did, and per particle which move was last accepted.
struct SweepResult {
    std::size_t de_proposals = 0, de_accepts = 0;
    std::size_t mutation_proposals = 0, mutation_accepts = 0;
    bool skipped = false;  ///< population fitness uniform: nothing attempted
    enum Moved : unsigned char { kNone, kDe, kMutation };
    std::vector<unsigned char> moved;
};

/// One Metropolis-Hastings sweep over a population (ALGORITHM.md E28-E30). Particle i has
/// target log_target(i, x) (its own ancestry) and current value log_tau[i]; fitness is log tau,
/// the rates of particle i use f_max, f_avg of the other particles (so they do not depend on
/// x_i). For each i in order: a DE-MC move
/// x* = x_i + gamma (x_B - x_C) + e with B != C != i uniform, attempted with probability
/// p_c = crossoverRate(max(f_i, f_B, f_C)) (symmetric in B, C, so the kernel is reversible),
/// then a mutation x* = x_i + chol(mutation[i]) xi attempted with p_m = mutationRate(f_i);
/// each accepted by E30. Every kernel leaves each particle's target invariant. Updates `xs`
/// and `log_tau` in place.
SweepResult moveSweep(std::vector<Pose2>& xs, std::vector<double>& log_tau,
                      const std::vector<PoseGaussian>& mutation,
                      const std::function<double(std::size_t, const Pose2&)>& log_target,
                      const MoveSweepParams& params, filter::Random& rng);

}  // namespace rbpf::annealed_ga
