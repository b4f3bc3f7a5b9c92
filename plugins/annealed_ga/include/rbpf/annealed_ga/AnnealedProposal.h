#pragma once

#include <rbpf/annealed_ga/AnnealedGaParams.h>
#include <rbpf/annealed_ga/IcpMatcher.h>
#include <rbpf/annealed_ga/PoseGaussian.h>
#include <rbpf/annealed_ga/ScanMatcher.h>
#include <rbpf/filter/Proposal.h>

#include <vector>

namespace rbpf::annealed_ga {

/// The annealed mixture proposal (ALGORITHM.md E4-E14): scan matching from x' = x_{t-1} (+) u
/// (hill climbing, or ICP with matcher = icp),
/// the K-sample Gaussian of the target around the match, and a draw from
/// q = alpha p_mot + (1 - alpha) N(mu, Sigma) (or the geometric bridge E14), weighted by
/// target / proposal (E10). A failed match falls back to the motion model (alpha = 1).
/// With draws = M > 1 each particle draws M poses that way and keeps one (keepOneDraw).
/// propose() is const and touches only its particle and random stream: thread-safe.
class AnnealedProposal : public filter::Proposal {
   public:
    explicit AnnealedProposal(const ProposalParams& params);

    void propose(const filter::StepContext& ctx, filter::Particle& p,
                 filter::Random& rng) const override;
    void endStep(const filter::StepContext& ctx, std::vector<filter::Particle>& particles,
                 filter::StepStats& stats) override;
    /// track_skipped: a skipped scan's pose is the climb (E5, hill climbing whatever the
    /// matcher: ICP takes no prior) from `pose` on log L + log p_mot
    /// (the motion from p's last update pose by odometry u), unless the match fails.
    bool refine(const filter::StepContext& ctx, const filter::Particle& p,
                Pose2& pose) const override;
    bool refines() const override { return p_.track_skipped; }

    /// The Gaussian of E6-E7 around `x_hat` for particle p (motion term included when
    /// `with_motion`, else L alone as Sigma_z of E14), and log eta in `log_eta`.
    PoseGaussian targetGaussian(const filter::StepContext& ctx, const filter::Particle& p,
                                const Pose2& x_hat, bool with_motion, double& log_eta) const;
    /// E13: alpha before the draw, from the match quality and the update index k (from 1).
    double scheduleAlpha(double quality, std::size_t k) const;
    /// The grid of E5 around `center`: K = n_l^2 n_a poses, as a lattice.
    filter::PoseLattice gridLattice(const Pose2& center) const;
    /// The grid's poses (gridLattice's, in its order).
    std::vector<Pose2> sampleGrid(const Pose2& center) const;
    /// Volume of one grid cell, Delta = s_l^2 s_a (E7).
    double gridCellVolume() const;
    const ScanMatcher& matcher() const { return matcher_; }
    const ProposalParams& params() const { return p_; }

   private:
    /// E5's failure test, for updates and refined skipped scans alike: quality below q_min, or
    /// no finite likelihood.
    bool failed(const MatchResult& m) const;
    /// One pose drawn for particle p, its log weight increment and log target (E3).
    struct Draw {
        Pose2 pose;
        double log_w = 0.0;
        double log_target = 0.0;
    };
    /// Sets p's pose to one of `draws` (keepOneDraw) and adds the log of their mean weight to
    /// p's log weight.
    static void keep(const std::vector<Draw>& draws, filter::Particle& p, filter::Random& rng);
    /// Motion-model covariance in world coordinates around x' (E14's Sigma_u).
    static Eigen::Matrix3d motionCovWorld(const filter::StepContext& ctx, const Pose2& prev);

    ProposalParams p_;
    ScanMatcher matcher_;
    IcpMatcher icp_;
    Eigen::Matrix3d floor_;  ///< Sigma_floor of E7
};

/// E10 in logs: log L + log p_mot - log q_alpha, q_alpha = alpha p_mot + (1 - alpha) N;
/// alpha = 1 gives exactly log L, alpha = 0 log L + log p_mot - log N (E11).
double logMixtureWeight(double log_l, double log_mot, double log_gauss, double alpha);

/// Local importance resampling over M draws from one particle's proposal: returns the index of
/// one, drawn with probability proportional to exp(log_w), and sets `log_mean` to
/// log((1/M) sum exp(log_w)). Keeping that draw with the mean as the weight increment is
/// properly weighted for the same target: E[mean w f(x_kept)] = E[(1/M) sum w_j f(x_j)] =
/// int tau f. With one draw it returns 0 and log_w[0] without touching `rng`. All -inf: 0.
std::size_t keepOneDraw(const std::vector<double>& log_w, filter::Random& rng, double& log_mean);

}  // namespace rbpf::annealed_ga
