#include <rbpf/annealed_ga/Diagnostics.h>
#include <rbpf/annealed_ga/GaResampler.h>
#include <rbpf/filter/Weights.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace rbpf::annealed_ga {

using filter::Particle;
using filter::ParticleOrigin;
using filter::WeightClass;

double GaResampler::logTargetOf(const filter::StepContext& ctx, const Particle& p) {
    return std::isfinite(p.info.log_target) ? p.info.log_target : ctx.logTarget(p, p.pose);
}

Eigen::Matrix3d GaResampler::mutationCov(const Particle& p) const {
    if (p.info.has_gaussian && p.info.cov.allFinite()) return p_.kappa * p_.kappa * p.info.cov;
    const Eigen::Vector3d d(p_.mut_sigma_xy * p_.mut_sigma_xy, p_.mut_sigma_xy * p_.mut_sigma_xy,
                            p_.mut_sigma_theta * p_.mut_sigma_theta);
    return d.asDiagonal();
}

void GaResampler::systematic(std::vector<Particle>& particles, const std::vector<double>& weights,
                             filter::Random& rng, filter::StepStats& stats) {
    std::vector<WeightClass> classes;
    for (const auto& p : particles) classes.push_back(p.weight_class);
    const std::vector<std::size_t> idx = filter::systematicIndices(weights, rng);
    filter::SystematicResampler::applyIndices(particles, idx);
    for (std::size_t j = 0; j < idx.size(); ++j) particles[j].weight_class = classes[idx[j]];
    stats.resampled = true;
}

void GaResampler::resample(const filter::StepContext& ctx, std::vector<Particle>& particles,
                           const std::vector<double>& weights, double n_eff, filter::Random& rng,
                           filter::StepStats& stats) {
    const std::size_t n = particles.size();
    // E16.
    if (n == 0 || !(n_eff < p_.beta * static_cast<double>(n))) return;
    const Classes classes = classify(weights, n_eff, p_.k_high, p_.c_low);
    for (std::size_t i = 0; i < n; ++i) particles[i].weight_class = classes.of[i];
    using Kind = filter::Diagnostic::Kind;
    stats.set(diag::kClassHigh, static_cast<double>(classes.high.size()), Kind::Count);
    stats.set(diag::kClassMedium, static_cast<double>(classes.medium.size()), Kind::Count);
    stats.set(diag::kClassLow, static_cast<double>(classes.low.size()), Kind::Count);
    if (p_.mode == GaMode::S) {
        runModeS(ctx, particles, weights, rng, stats);
        return;
    }
    if (classes.high.empty() || classes.low.empty()) {
        systematic(particles, weights, rng, stats);  // E18: nothing to recombine
        return;
    }
    runModeP(ctx, particles, weights, classes, rng, stats);
}

void GaResampler::runModeP(const filter::StepContext& ctx, std::vector<Particle>& particles,
                           const std::vector<double>& weights, const Classes& classes,
                           filter::Random& rng, filter::StepStats& stats) const {
    const std::size_t n = particles.size();
    // E19/E20 fitness: f_i = l_i - min l (log-weights; non-finite ones count as the minimum).
    std::vector<double> ell(n);
    double l_min = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < n; ++i) {
        ell[i] = weights[i] > 0.0 ? std::log(weights[i]) : -std::numeric_limits<double>::infinity();
        if (std::isfinite(ell[i])) l_min = std::min(l_min, ell[i]);
    }
    std::vector<double> f(n);
    double f_max = 0.0, f_sum = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
        f[i] = std::isfinite(ell[i]) ? ell[i] - l_min : 0.0;
        f_max = std::max(f_max, f[i]);
        f_sum += f[i];
    }
    const double f_avg = f_sum / static_cast<double>(n);
    if (!(f_max - f_avg >= p_.epsilon)) {
        systematic(particles, weights, rng, stats);
        return;
    }

    // Parents are drawn from H in proportion to their weights.
    std::vector<double> cum;
    double total = 0.0;
    for (std::size_t h : classes.high) cum.push_back(total += weights[h]);
    const auto drawHigh = [&]() -> std::size_t {
        const double u = rng.uniform() * total;
        const auto it = std::upper_bound(cum.begin(), cum.end(), u);
        return classes.high[std::min<std::size_t>(it - cum.begin(), cum.size() - 1)];
    };

    // Only the slots of L are written below, each after it was last read: parents (of H) and
    // the L particle's own pose are read in place.
    const std::vector<Particle>& parents = particles;
    std::vector<double> new_log_w(ell);
    std::size_t crossovers = 0, mutations = 0;
    for (std::size_t i : classes.low) {
        const std::size_t h = drawHigh();
        const Particle& ph = parents[h];
        Particle child = ph;  // E23: the child is the H parent's map and path
        const double log_tau_h = logTargetOf(ctx, ph);
        const double p_c = crossoverRate(std::max(f[h], f[i]), f_max, f_avg, p_.k1, p_.k3);
        child.origin = ParticleOrigin::Copy;
        if (rng.uniform() < p_c) {
            const double lambda = p_.crossover_lambda == CrossoverLambda::TowardsHigh
                                      ? rng.uniform(0.5, 1.0)
                                      : rng.uniform();
            child.pose = crossover(parents[i].pose, ph.pose, lambda);
            child.origin = ParticleOrigin::Crossover;
            ++crossovers;
        }
        // E26 on the inherited ancestry; E20 on the child's log-weight fitness.
        double log_tau =
            child.origin == ParticleOrigin::Copy ? log_tau_h : ctx.logTarget(child, child.pose);
        double delta = log_tau - log_tau_h;
        const double p_m = mutationRate(f[h] + delta, f_max, f_avg, p_.k2, p_.k4, p_.pm_floor);
        if (rng.uniform() < p_m) {
            const PoseGaussian mut(Pose2{}, mutationCov(ph));
            if (mut.valid()) {
                child.pose = perturb(child.pose, mut.sampleOffset(rng));
                child.origin = ParticleOrigin::Mutation;
                log_tau = ctx.logTarget(child, child.pose);
                delta = log_tau - log_tau_h;
                ++mutations;
            }
        }
        if (!std::isfinite(delta)) delta = -std::numeric_limits<double>::infinity();
        // E27: w_child = w_h exp(log tau(x_child) - log tau(x_h)).
        const double child_log_w = ell[h] + delta;
        if (p_.greedy_replacement && !(child_log_w > ell[i])) continue;
        child.weight_class = WeightClass::Low;
        child.info.log_target = log_tau;
        particles[i] = std::move(child);
        new_log_w[i] = child_log_w;
    }
    for (std::size_t i = 0; i < n; ++i) particles[i].log_weight = new_log_w[i];
    stats.set(diag::kGaRound, 1.0, filter::Diagnostic::Kind::Event);
    stats.count(diag::kCrossovers, static_cast<double>(crossovers));
    stats.count(diag::kMutations, static_cast<double>(mutations));
    if (p_.resample_after_ga) {
        std::vector<double> lw(n);
        for (std::size_t i = 0; i < n; ++i) lw[i] = particles[i].log_weight;
        double ne = 0.0;
        const std::vector<double> w = filter::normaliseLogWeights(lw, ne);
        const std::vector<std::size_t> idx = filter::systematicIndices(w, rng);
        std::vector<ParticleOrigin> origins;
        for (const auto& p : particles) origins.push_back(p.origin);
        std::vector<WeightClass> cls;
        for (const auto& p : particles) cls.push_back(p.weight_class);
        filter::SystematicResampler::applyIndices(particles, idx);
        for (std::size_t j = 0; j < n; ++j) {
            // A copy of a GA child stays a GA child for the inspector; the class is its slot's.
            if (origins[idx[j]] != ParticleOrigin::Proposal) particles[j].origin = origins[idx[j]];
            particles[j].weight_class = cls[idx[j]];
        }
        stats.resampled = true;
    }
}

void GaResampler::runModeS(const filter::StepContext& ctx, std::vector<Particle>& particles,
                           const std::vector<double>& weights, filter::Random& rng,
                           filter::StepStats& stats) const {
    // E28-E30 step 1: systematic resampling; every particle keeps its ancestor's map and prior.
    systematic(particles, weights, rng, stats);
    stats.set(diag::kGaRound, 1.0, filter::Diagnostic::Kind::Event);
    const std::size_t n = particles.size();
    std::vector<Pose2> xs(n);
    std::vector<double> log_tau(n);
    std::vector<PoseGaussian> mut(n);
    for (std::size_t i = 0; i < n; ++i) {
        xs[i] = particles[i].pose;
        log_tau[i] = logTargetOf(ctx, particles[i]);
        mut[i] = PoseGaussian(Pose2{}, mutationCov(particles[i]));
    }
    MoveSweepParams mp;
    mp.gamma = p_.demc_gamma;
    mp.gamma_random = p_.demc_gamma_random;
    mp.jitter = p_.demc_jitter;
    mp.k1 = p_.k1;
    mp.k2 = p_.k2;
    mp.k3 = p_.k3;
    mp.k4 = p_.k4;
    mp.rate_floor = p_.pm_floor;
    mp.epsilon = p_.epsilon;
    // Step 3: MH on the particle's own ancestry, tau^(a_i).
    const SweepResult r = moveSweep(
        xs, log_tau, mut,
        [&](std::size_t i, const Pose2& x) { return ctx.logTarget(particles[i], x); }, mp, rng);
    for (std::size_t i = 0; i < n; ++i) {
        Particle& p = particles[i];
        if (r.moved[i] == SweepResult::kNone) continue;
        p.pose = xs[i];
        p.info.log_target = log_tau[i];
        p.origin = r.moved[i] == SweepResult::kDe ? ParticleOrigin::Move : ParticleOrigin::Mutation;
    }
    stats.count(diag::kMhProposals, static_cast<double>(r.de_proposals + r.mutation_proposals));
    stats.count(diag::kMhAccepts, static_cast<double>(r.de_accepts + r.mutation_accepts));
    stats.count(diag::kCrossovers, static_cast<double>(r.de_accepts));
    stats.count(diag::kMutations, static_cast<double>(r.mutation_accepts));
}

}  // namespace rbpf::annealed_ga
