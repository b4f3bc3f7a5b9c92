#pragma once

#include <rbpf/core/Pose2.h>
#include <rbpf/filter/LikelihoodField.h>
#include <rbpf/filter/MotionModel.h>
#include <rbpf/filter/Particle.h>
#include <rbpf/filter/Random.h>
#include <rbpf/filter/StepStats.h>
#include <rbpf/io/Step.h>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace rbpf::filter {

/// Everything a proposal or resampler sees about the current update step (read-only).
struct StepContext {
    std::size_t k = 0;  ///< index of this update among processed (non-skipped) scans, from 1
    std::size_t step_index = 0;      ///< Step::index of the scan
    Pose2 u;                         ///< odometry increment since the previous processed scan (E0)
    const io::Step* step = nullptr;  ///< the scan and odometry
    const ScanPoints* points = nullptr;            ///< decimated scan points, robot frame (for E2)
    const MotionModel* motion = nullptr;           ///< E1
    const LikelihoodField* observation = nullptr;  ///< E2 (lambda included)
    std::uint64_t seed = 0;  ///< the engine seed, to derive extra Random::stream()s

    /// lambda * log L(x) on particle p's map (its map does not yet contain this scan).
    double logLikelihood(const Particle& p, const Pose2& x) const {
        return observation->logLikelihood(p.map, *points, x);
    }
    /// logLikelihood at every pose of `lattice` (LikelihoodField's lattice form), into out.
    void logLikelihood(const Particle& p, const PoseLattice& lattice,
                       std::vector<double>& out) const {
        observation->logLikelihood(p.map, *points, lattice, out);
    }
    /// log p(x | p.prev_pose, u), E1.
    double logMotion(const Particle& p, const Pose2& x) const { return motionOf(p)(x); }
    /// logMotion(p, .) as a function, for many poses of one particle.
    MotionModel::Density motionOf(const Particle& p) const {
        return motion->density(p.prev_pose, u);
    }
    /// log tau(x) = log L(x) + log p_mot(x) for particle p's ancestry (E3, E26).
    double logTarget(const Particle& p, const Pose2& x) const {
        return logLikelihood(p, x) + logMotion(p, x);
    }
};

/// The proposal seam: moves every particle from x_{t-1} to x_t and updates its log-weight.
/// On entry to propose(): p.prev_pose = p.pose = x_{t-1}, p.info reset. It must set p.pose, add
/// the log importance weight to p.log_weight and may fill p.info. propose() is called for
/// different particles from up to two threads at once: it must touch only `p` and `rng`
/// (`rng` is a stream private to this particle and step, so results never depend on threads).
class Proposal {
   public:
    virtual ~Proposal() = default;
    /// Once per update, before any propose() (single thread).
    virtual void beginStep(const StepContext& /*ctx*/) {}
    virtual void propose(const StepContext& ctx, Particle& p, Random& rng) const = 0;
    /// Once per update, after every propose() (single thread); may add to `stats`.
    virtual void endStep(const StepContext& /*ctx*/, std::vector<Particle>& /*particles*/,
                         StepStats& /*stats*/) {}
    /// On a skipped scan (no update): may move `pose`, particle p's current pose moved by this
    /// scan's odometry, to where the scan fits p's map, and return true. Nothing else changes:
    /// no weight, no map insert. `ctx` has the scan's points and `u`, the odometry since the
    /// last update. Thread-safe like propose().
    virtual bool refine(const StepContext& /*ctx*/, const Particle& /*p*/, Pose2& /*pose*/) const {
        return false;
    }
    /// Whether refine() may move poses: when false the engine does not call it.
    virtual bool refines() const { return false; }
};

/// The resampler seam, called after the weight update and before the scan is inserted into the
/// maps. `weights` are the normalised weights (E15) of `particles` and `n_eff` their N_eff;
/// the resampler decides (E16) whether to act. It may replace particles by copies of others
/// (plain assignment: maps and paths are shared copy-on-write), move them, change log-weights,
/// and must keep the count. A copy keeps its source's `ancestor` (before resampling particle i
/// has ancestor i); set `origin` and `weight_class` on the particles you write, and in `stats`
/// `resampled` / `ga_round` and the other counters it uses. Single thread.
class Resampler {
   public:
    virtual ~Resampler() = default;
    virtual void resample(const StepContext& ctx, std::vector<Particle>& particles,
                          const std::vector<double>& weights, double n_eff, Random& rng,
                          StepStats& stats) = 0;
};

/// Built-in proposal: the motion model (E1), weight += lambda * log L(x) (E11 with alpha = 1).
class MotionProposal : public Proposal {
   public:
    void propose(const StepContext& ctx, Particle& p, Random& rng) const override;
};

/// Built-in resampler: systematic resampling when N_eff < beta N (E16); all log-weights 0.
class SystematicResampler : public Resampler {
   public:
    explicit SystematicResampler(double beta = 0.5) : beta_(beta) {}
    void resample(const StepContext& ctx, std::vector<Particle>& particles,
                  const std::vector<double>& weights, double n_eff, Random& rng,
                  StepStats& stats) override;

    /// Replaces `particles` by copies of particles[idx[j]] (origin Copy unless idx[j] == j),
    /// log-weights 0. Reusable by other resamplers.
    static void applyIndices(std::vector<Particle>& particles, const std::vector<std::size_t>& idx);

   private:
    double beta_;
};

}  // namespace rbpf::filter
