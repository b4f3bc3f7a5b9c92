#include <rbpf/annealed_ga/AnnealedGaParams.h>
#include <rbpf/core/Errors.h>

#include <string>

namespace rbpf::annealed_ga {

namespace {

constexpr auto real = &ParamSpec::real;
constexpr auto integer = &ParamSpec::integer;
constexpr auto flag = &ParamSpec::flag;
constexpr auto choice = &ParamSpec::choice;

constexpr double kLinearUpdate = 0.05;    ///< m: one cell at the default resolution
constexpr double kAngularUpdate = 0.025;  ///< rad: the K grid's angular step
constexpr double kTemperCess = 0.9;

const char* scheduleName(AlphaSchedule s) {
    switch (s) {
        case AlphaSchedule::Constant:
            return "constant";
        case AlphaSchedule::Cooling:
            return "cooling";
        case AlphaSchedule::Quality:
            break;
    }
    return "quality";
}

}  // namespace

std::vector<ParamSpec> annealedGaParamSpecs() {
    const ProposalParams p;
    const GaParams g;
    std::vector<ParamSpec> s = filter::rbpfCommonParams();
    // docs/TUNING.md: every scan in which the robot moved by a cell or turned by one K-grid
    // step is used, and weight increments are tempered to a conditional ESS of 0.9 N.
    for (ParamSpec& c : s) {
        if (c.name == "linear_update") c.default_value = kLinearUpdate;
        if (c.name == "angular_update") c.default_value = kAngularUpdate;
        if (c.name == "temper_cess") c.default_value = kTemperCess;
    }
    const std::vector<ParamSpec> own = {
        choice("mode", g.mode == GaMode::P ? "P" : "S", {"P", "S"},
               "P: the paper's genetic resampling, weights E27; S: resample-move, MH (E28-E30)"),
        choice("proposal_form", p.form == ProposalForm::Linear ? "linear" : "geometric",
               {"linear", "geometric"}, "linear mixture E9 or geometric bridge E14"),
        choice("alpha_schedule", scheduleName(p.schedule), {"constant", "quality", "cooling"},
               "how alpha, the motion-model share, is set (E13)"),
        real("alpha", p.alpha, 0.0, 1.0,
             "constant schedule: alpha (0: GMapping's improved proposal, 1: motion model)"),
        real("alpha_max", p.alpha_max, 0.0, 1.0, "alpha for a poor match / at the start (E13)"),
        real("alpha_min", p.alpha_min, 0.0, 1.0, "alpha for a perfect match / cooled (E13)"),
        real("alpha_gamma", p.alpha_gamma, 0.0, 1.0, "cooling factor per processed scan (E13 c)"),
        choice("matcher", p.matcher == Matcher::Icp ? "icp" : "hill", {"hill", "icp"},
               "E5: hill climbing on the likelihood field, or MRPT's ICP (CICP) on the "
               "particle's occupied cells"),
        real("match_lstep", p.lstep, 1e-4, 1.0, "hill climbing: initial linear step (m) (E5)"),
        real("match_astep", p.astep, 1e-4, 1.0, "hill climbing: initial angular step (rad)"),
        integer("match_iterations", p.iterations, 0, 30, "hill climbing: step halvings"),
        real("match_min_quality", p.min_quality, 0.0, 1.0,
             "q_min: the match fails below this quality (mean hit term in [0, 1])"),
        real("grid_linear_range", p.grid_lrange, 0.0, 1.0, "R_l: half-width of the K grid (m)"),
        real("grid_linear_step", p.grid_lstep, 1e-4, 1.0, "s_l: K-grid spacing (m)"),
        real("grid_angular_range", p.grid_arange, 0.0, 1.0, "R_a: half-width of the K grid (rad)"),
        real("grid_angular_step", p.grid_astep, 1e-4, 1.0, "s_a: K-grid spacing (rad)"),
        flag("track_skipped", p.track_skipped,
             "a skipped scan (below linear/angular_update) puts in each particle's path the climb "
             "on log L + log p_mot from its odometry pose (the scan's E3 target); no weight "
             "change, no map insert, and the next update still predicts from odometry"),
        integer("draws", p.draws, 1, 1024,
                "draws from the proposal per particle: one is kept with probability "
                "proportional to its weight (E10), and the particle's weight grows by their mean "
                "(local importance resampling; properly weighted for the same target); 1 is the "
                "paper's single draw"),
        real("class_k_high", g.k_high, 0.0, 10.0,
             "k_H: high class is N w >= 1 + k_H sqrt(N/N_eff - 1) (E18)"),
        real("class_c_low", g.c_low, 0.0, 1.0, "c_L: low class is N w < c_L (E18)"),
        real("ga_k1", g.k1, 0.0, 1.0, "Srinivas-Patnaik k1 (crossover, fit parents) (E19)"),
        real("ga_k2", g.k2, 0.0, 1.0, "Srinivas-Patnaik k2 (mutation, fit particles) (E20)"),
        real("ga_k3", g.k3, 0.0, 1.0, "Srinivas-Patnaik k3 (crossover, unfit parents)"),
        real("ga_k4", g.k4, 0.0, 1.0, "Srinivas-Patnaik k4 (mutation, unfit particles)"),
        real("ga_pm_floor", g.pm_floor, 0.0, 1.0, "lower bound of p_m (and of p_c in mode S)"),
        real("ga_epsilon", g.epsilon, 0.0, 1e3, "skip the GA when f_max - f_avg < this"),
        choice("crossover_lambda",
               g.crossover_lambda == CrossoverLambda::Uniform ? "uniform" : "towards_high",
               {"uniform", "towards_high"}, "lambda_c ~ U(0,1) or U(0.5,1) (E23)"),
        real("mutation_kappa", g.kappa, 0.0, 10.0, "Sigma_mut = kappa^2 Sigma^(h) (E25)"),
        real("mutation_sigma_xy", g.mut_sigma_xy, 0.0, 1.0,
             "mutation sigma (m) when the parent has no Gaussian"),
        real("mutation_sigma_theta", g.mut_sigma_theta, 0.0, 1.0,
             "mutation sigma (rad) when the parent has no Gaussian"),
        flag("resample_after_ga", g.resample_after_ga,
             "mode P: systematic resampling after the GA (weights 1/N)"),
        flag("greedy_replacement", g.greedy_replacement,
             "mode P: keep the low particle when the child is not fitter"),
        real("demc_gamma", g.demc_gamma, 0.0, 2.0, "mode S: gamma of the DE-MC move (E28)"),
        flag("demc_gamma_random", g.demc_gamma_random, "mode S: gamma ~ U(0.5, 1) instead"),
        real("demc_jitter", g.demc_jitter, 0.0, 1.0, "mode S: b of the DE-MC jitter (m, rad)"),
    };
    s.insert(s.end(), own.begin(), own.end());
    return s;
}

AnnealedGaParams annealedGaParamsFrom(const ParamSet& ps) {
    AnnealedGaParams a;
    a.common = filter::fromParamSet(ps);
    ProposalParams& p = a.proposal;
    const std::string& form = ps.getString("proposal_form");
    p.form = form == "geometric" ? ProposalForm::Geometric : ProposalForm::Linear;
    const std::string& sched = ps.getString("alpha_schedule");
    p.schedule = sched == "constant"  ? AlphaSchedule::Constant
                 : sched == "cooling" ? AlphaSchedule::Cooling
                                      : AlphaSchedule::Quality;
    p.alpha = ps.getDouble("alpha");
    p.alpha_max = ps.getDouble("alpha_max");
    p.alpha_min = ps.getDouble("alpha_min");
    p.alpha_gamma = ps.getDouble("alpha_gamma");
    p.matcher = ps.getString("matcher") == "icp" ? Matcher::Icp : Matcher::HillClimb;
    p.lstep = ps.getDouble("match_lstep");
    p.astep = ps.getDouble("match_astep");
    p.iterations = static_cast<int>(ps.getInt("match_iterations"));
    p.min_quality = ps.getDouble("match_min_quality");
    p.grid_lrange = ps.getDouble("grid_linear_range");
    p.grid_lstep = ps.getDouble("grid_linear_step");
    p.grid_arange = ps.getDouble("grid_angular_range");
    p.grid_astep = ps.getDouble("grid_angular_step");
    p.track_skipped = ps.getBool("track_skipped");
    p.draws = static_cast<int>(ps.getInt("draws"));
    if (p.alpha_min > p.alpha_max)
        throw ConfigError("parameter 'alpha_min' (" + std::to_string(p.alpha_min) +
                          ") must not exceed 'alpha_max' (" + std::to_string(p.alpha_max) + ")");
    if (p.grid_lrange / p.grid_lstep > 20.0 || p.grid_arange / p.grid_astep > 20.0)
        throw ConfigError(
            "parameters 'grid_linear_range'/'grid_linear_step' or 'grid_angular_range'/"
            "'grid_angular_step': more than 41 grid values per axis");

    GaParams& g = a.ga;
    g.mode = ps.getString("mode") == "S" ? GaMode::S : GaMode::P;
    g.beta = a.common.beta;
    g.k_high = ps.getDouble("class_k_high");
    g.c_low = ps.getDouble("class_c_low");
    g.k1 = ps.getDouble("ga_k1");
    g.k2 = ps.getDouble("ga_k2");
    g.k3 = ps.getDouble("ga_k3");
    g.k4 = ps.getDouble("ga_k4");
    g.pm_floor = ps.getDouble("ga_pm_floor");
    g.epsilon = ps.getDouble("ga_epsilon");
    g.crossover_lambda = ps.getString("crossover_lambda") == "towards_high"
                             ? CrossoverLambda::TowardsHigh
                             : CrossoverLambda::Uniform;
    g.kappa = ps.getDouble("mutation_kappa");
    g.mut_sigma_xy = ps.getDouble("mutation_sigma_xy");
    g.mut_sigma_theta = ps.getDouble("mutation_sigma_theta");
    g.resample_after_ga = ps.getBool("resample_after_ga");
    g.greedy_replacement = ps.getBool("greedy_replacement");
    g.demc_gamma = ps.getDouble("demc_gamma");
    g.demc_gamma_random = ps.getBool("demc_gamma_random");
    g.demc_jitter = ps.getDouble("demc_jitter");
    return a;
}

}  // namespace rbpf::annealed_ga
