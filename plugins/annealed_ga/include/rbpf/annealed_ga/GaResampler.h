#pragma once

#include <rbpf/annealed_ga/AnnealedGaParams.h>
#include <rbpf/annealed_ga/GaOperators.h>
#include <rbpf/filter/Proposal.h>

namespace rbpf::annealed_ga {

/// Adaptive genetic resampling (ALGORITHM.md E15-E30), run when N_eff < beta N.
/// Mode P (the paper's): classes H/M/L (E18); every L particle is replaced by a copy of an H
/// parent (map and path) whose pose is crossed over with the L pose (E23) and maybe mutated
/// (E25), at Srinivas-Patnaik rates on log-weight fitness (E19, E20), with weight E27; H and M
/// keep their weights. Mode S: systematic resampling, then an MH move sweep (E28-E30) on each
/// particle's own ancestry, weights 1/N. If H or L is empty, or the fitness is uniform, it
/// resamples systematically. The scan is inserted by the engine afterwards. Single thread.
class GaResampler : public filter::Resampler {
   public:
    explicit GaResampler(const GaParams& params) : p_(params) {}

    void resample(const filter::StepContext& ctx, std::vector<filter::Particle>& particles,
                  const std::vector<double>& weights, double n_eff, filter::Random& rng,
                  filter::StepStats& stats) override;

    /// Sigma_mut of particle p (E25): kappa^2 Sigma^(h) from p.info, else the fixed diagonal.
    Eigen::Matrix3d mutationCov(const filter::Particle& p) const;
    const GaParams& params() const { return p_; }

   private:
    void runModeP(const filter::StepContext& ctx, std::vector<filter::Particle>& particles,
                  const std::vector<double>& weights, const Classes& classes, filter::Random& rng,
                  filter::StepStats& stats) const;
    void runModeS(const filter::StepContext& ctx, std::vector<filter::Particle>& particles,
                  const std::vector<double>& weights, filter::Random& rng,
                  filter::StepStats& stats) const;
    static void systematic(std::vector<filter::Particle>& particles,
                           const std::vector<double>& weights, filter::Random& rng,
                           filter::StepStats& stats);
    /// log tau of p at its current pose, from p.info when the proposal computed it (E26).
    static double logTargetOf(const filter::StepContext& ctx, const filter::Particle& p);

    GaParams p_;
};

}  // namespace rbpf::annealed_ga
