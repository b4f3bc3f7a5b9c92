#pragma once

#include <rbpf/core/Params.h>
#include <rbpf/filter/RbpfParams.h>

#include <vector>

namespace rbpf::annealed_ga {

/// How alpha (the motion-model share of the mixture, E9) is chosen per particle (E13).
enum class AlphaSchedule { Constant, Quality, Cooling };
/// Linear mixture E9/E10 (default) or the geometric bridge E14.
enum class ProposalForm { Linear, Geometric };
/// Mode P: the paper's GA with weights E27; mode S: resample-move with MH (E28-E30).
enum class GaMode { P, S };
/// E5's matcher: hill climbing on the likelihood field, or MRPT's ICP on the particle's grid.
enum class Matcher { HillClimb, Icp };
/// Crossover coefficient lambda_c ~ U(0,1) (Uniform) or U(0.5,1) (TowardsHigh), E23.
enum class CrossoverLambda { Uniform, TowardsHigh };

/// The annealed mixture proposal's options (ALGORITHM.md sections 2, 3 and 12).
struct ProposalParams {
    ProposalForm form = ProposalForm::Linear;
    AlphaSchedule schedule = AlphaSchedule::Quality;
    double alpha = 0.6;      ///< the constant schedule's alpha; 0 is GMapping's proposal
    double alpha_max = 0.6;  ///< E13 (b), (c)
    double alpha_min = 0.02;
    double alpha_gamma = 0.9;  ///< cooling factor per processed scan, E13 (c)
    Matcher matcher = Matcher::HillClimb;
    double lstep = 0.05;         ///< hill-climb initial linear step, m (E5)
    double astep = 0.05;         ///< hill-climb initial angular step, rad
    int iterations = 5;          ///< hill-climb step halvings
    double min_quality = 0.1;    ///< q_min: a match with quality below it fails (E5)
    double grid_lrange = 0.05;   ///< R_l, m (E5 grid)
    double grid_lstep = 0.025;   ///< s_l, m
    double grid_arange = 0.05;   ///< R_a, rad
    double grid_astep = 0.025;   ///< s_a, rad
    bool track_skipped = false;  ///< skipped scans' path poses: climb on L p_mot (no weight)
    /// M draws from q per particle, one kept (keepOneDraw in AnnealedProposal.h); 1 is the
    /// paper's single draw. 16: bench/draws.yaml.
    int draws = 16;
};

/// The genetic resampler's options (ALGORITHM.md sections 4-7 and 12).
struct GaParams {
    GaMode mode = GaMode::S;  ///< docs/TUNING.md: S is the default, P the paper's method
    double beta = 0.5;        ///< act when N_eff < beta N (E16)
    double k_high = 1.0;      ///< k_H of c_H = 1 + k_H sqrt(N/N_eff - 1) (E18)
    double c_low = 0.5;       ///< c_L (E18), in units of 1/N
    double k1 = 1.0, k2 = 0.5, k3 = 1.0, k4 = 0.5;  ///< Srinivas-Patnaik constants (E19, E20)
    double pm_floor = 0.005;  ///< p_m >= this (E20); in mode S also p_c >= this
    double epsilon = 1e-9;    ///< skip the GA when f_max - f_avg < epsilon
    CrossoverLambda crossover_lambda = CrossoverLambda::Uniform;
    double kappa = 1.5;               ///< Sigma_mut = kappa^2 Sigma^(h) (E25)
    double mut_sigma_xy = 0.02;       ///< fallback mutation sigma when no Gaussian was built, m
    double mut_sigma_theta = 0.01;    ///< rad
    bool resample_after_ga = false;   ///< mode P: systematic resampling after the GA
    bool greedy_replacement = false;  ///< mode P: keep the low particle if the child is not fitter
    double demc_gamma = 0.9716;       ///< gamma of the DE-MC move, 2.38 / sqrt(2 * 3) (E28)
    bool demc_gamma_random = false;   ///< gamma ~ U(0.5, 1) instead
    double demc_jitter = 0.005;       ///< b of e ~ N(0, b^2 I), m and rad (E28)
};

/// Everything the annealed-ga filter is configured with.
struct AnnealedGaParams {
    filter::RbpfParams common;
    ProposalParams proposal;
    GaParams ga;
};

/// ParamSpecs of the filter: rbpfCommonParams() plus its own (defaults: ALGORITHM.md §12).
std::vector<ParamSpec> annealedGaParamSpecs();

/// Parameters from a ParamSet declared with annealedGaParamSpecs(). Throws ConfigError naming
/// the parameter when values are inconsistent (e.g. alpha_min > alpha_max).
AnnealedGaParams annealedGaParamsFrom(const ParamSet& params);

}  // namespace rbpf::annealed_ga
