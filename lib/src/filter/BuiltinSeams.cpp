#include <rbpf/filter/Proposal.h>
#include <rbpf/filter/Weights.h>

namespace rbpf::filter {

void MotionProposal::propose(const StepContext& ctx, Particle& p, Random& rng) const {
    // Sampling from p(x | x_{t-1}, u) makes the weight ratio tau / q = L (ALGORITHM.md E11,
    // alpha = 1).
    p.pose = ctx.motion->sample(p.prev_pose, ctx.u, rng);
    p.log_weight += ctx.logLikelihood(p, p.pose);
    p.info.alpha = 1.0;
}

void SystematicResampler::applyIndices(std::vector<Particle>& particles,
                                       const std::vector<std::size_t>& idx) {
    // A source's last copy takes it by move: only the duplicates copy (tile pointers, path).
    std::vector<std::size_t> last(particles.size(), idx.size());
    for (std::size_t j = 0; j < idx.size(); ++j) last[idx[j]] = j;
    std::vector<Particle> next;
    next.reserve(idx.size());
    for (std::size_t j = 0; j < idx.size(); ++j) {
        // Either keeps the source's ancestor.
        if (last[idx[j]] == j)
            next.push_back(std::move(particles[idx[j]]));
        else
            next.push_back(particles[idx[j]]);
        Particle& q = next.back();
        q.origin = idx[j] == j ? q.origin : ParticleOrigin::Copy;
        q.log_weight = 0.0;
    }
    particles = std::move(next);
}

void SystematicResampler::resample(const StepContext& /*ctx*/, std::vector<Particle>& particles,
                                   const std::vector<double>& weights, double n_eff, Random& rng,
                                   StepStats& stats) {
    // ALGORITHM.md E16.
    if (!(n_eff < beta_ * static_cast<double>(particles.size()))) return;
    applyIndices(particles, systematicIndices(weights, rng));
    stats.resampled = true;
}

}  // namespace rbpf::filter
