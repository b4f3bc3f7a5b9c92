#include <rbpf/annealed_ga/AnnealedProposal.h>
#include <rbpf/annealed_ga/Diagnostics.h>

#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <limits>

namespace rbpf::annealed_ga {

namespace {

int gridCount(double range, double step) {
    return static_cast<int>(std::floor(2.0 * range / step + 1e-9)) + 1;
}

}  // namespace

double logMixtureWeight(double log_l, double log_mot, double log_gauss, double alpha) {
    // ALGORITHM.md E10; alpha = 1 is returned exactly as log L (E11), so the motion density
    // cancels without rounding.
    if (alpha >= 1.0) return log_l;
    const double ninf = -std::numeric_limits<double>::infinity();
    const double motion_part = alpha > 0.0 ? std::log(alpha) + log_mot : ninf;
    const double gauss_part = std::log1p(-alpha) + log_gauss;
    return log_l + log_mot - logSumExp(motion_part, gauss_part);
}

std::size_t keepOneDraw(const std::vector<double>& log_w, filter::Random& rng, double& log_mean) {
    log_mean = log_w.empty() ? -std::numeric_limits<double>::infinity() : log_w[0];
    if (log_w.size() <= 1) return 0;
    const double top = *std::max_element(log_w.begin(), log_w.end());
    if (!(top > -std::numeric_limits<double>::infinity())) return 0;
    double sum = 0.0;
    for (double v : log_w) sum += std::exp(v - top);
    log_mean = top + std::log(sum / static_cast<double>(log_w.size()));
    double u = rng.uniform() * sum;
    for (std::size_t j = 0; j < log_w.size(); ++j) {
        u -= std::exp(log_w[j] - top);
        if (u < 0.0) return j;
    }
    // Rounding left u at or just above 0: the last draw with any weight.
    std::size_t j = log_w.size() - 1;
    while (j > 0 && !(log_w[j] > -std::numeric_limits<double>::infinity())) --j;
    return j;
}

void AnnealedProposal::keep(const std::vector<Draw>& draws, filter::Particle& p,
                            filter::Random& rng) {
    std::vector<double> log_w(draws.size());
    for (std::size_t j = 0; j < draws.size(); ++j) log_w[j] = draws[j].log_w;
    double log_mean = 0.0;
    const Draw& kept = draws[keepOneDraw(log_w, rng, log_mean)];
    p.pose = kept.pose;
    p.log_weight += log_mean;
    p.info.log_target = kept.log_target;
}

AnnealedProposal::AnnealedProposal(const ProposalParams& params)
    : p_(params), matcher_(params.lstep, params.astep, params.iterations) {
    if (p_.matcher == Matcher::Icp) IcpMatcher::load();  // fails here, not in the first step
    // E7: Sigma_floor = diag(s_l^2/12, s_l^2/12, s_a^2/12), the variance of one grid cell.
    floor_ =
        Eigen::Vector3d(p_.grid_lstep * p_.grid_lstep / 12.0, p_.grid_lstep * p_.grid_lstep / 12.0,
                        p_.grid_astep * p_.grid_astep / 12.0)
            .asDiagonal();
}

bool AnnealedProposal::failed(const MatchResult& m) const {
    return !(m.quality >= p_.min_quality) || !std::isfinite(m.log_l);
}

double AnnealedProposal::scheduleAlpha(double quality, std::size_t k) const {
    switch (p_.schedule) {
        case AlphaSchedule::Constant:
            return p_.alpha;
        case AlphaSchedule::Cooling:
            // E13 (c): alpha_k = max(alpha_min, alpha_max gamma^k).
            return std::max(p_.alpha_min,
                            p_.alpha_max * std::pow(p_.alpha_gamma, static_cast<double>(k)));
        case AlphaSchedule::Quality:
            break;
    }
    // E13 (b): a good match (quality near 1) trusts the observation-driven Gaussian.
    const double g = std::clamp(quality, 0.0, 1.0);
    return p_.alpha_min + (p_.alpha_max - p_.alpha_min) * (1.0 - g);
}

filter::PoseLattice AnnealedProposal::gridLattice(const Pose2& c) const {
    const int nl = gridCount(p_.grid_lrange, p_.grid_lstep);
    const int na = gridCount(p_.grid_arange, p_.grid_astep);
    filter::PoseLattice g;
    for (int i = 0; i < nl; ++i) {
        g.x.push_back(c.x - p_.grid_lrange + i * p_.grid_lstep);
        g.y.push_back(c.y - p_.grid_lrange + i * p_.grid_lstep);
    }
    for (int k = 0; k < na; ++k)
        g.theta.push_back(wrapAngle(c.theta - p_.grid_arange + k * p_.grid_astep));
    return g;
}

std::vector<Pose2> AnnealedProposal::sampleGrid(const Pose2& c) const {
    return gridLattice(c).poses();
}

double AnnealedProposal::gridCellVolume() const {
    return p_.grid_lstep * p_.grid_lstep * p_.grid_astep;
}

PoseGaussian AnnealedProposal::targetGaussian(const filter::StepContext& ctx,
                                              const filter::Particle& p, const Pose2& x_hat,
                                              bool with_motion, double& log_eta) const {
    const filter::PoseLattice lattice = gridLattice(x_hat);
    const std::vector<Pose2> xs = lattice.poses();
    std::vector<double> g;
    // E6: g_j = log L(x_j) + log p_mot(x_j) (E14's Sigma_z: log L alone).
    ctx.logLikelihood(p, lattice, g);
    const filter::MotionModel::Density log_motion = ctx.motionOf(p);
    for (std::size_t j = 0; j < xs.size(); ++j)
        g[j] = g[j] + (with_motion ? log_motion(xs[j]) : 0.0);
    const MomentFit fit = fitMoments(lattice, g, floor_);
    log_eta = fit.ok ? fit.log_sum : -std::numeric_limits<double>::infinity();
    if (!fit.ok) return PoseGaussian();
    return PoseGaussian(with_motion ? fit.mean : x_hat, fit.cov);
}

Eigen::Matrix3d AnnealedProposal::motionCovWorld(const filter::StepContext& ctx,
                                                 const Pose2& prev) {
    // E1 noise is diagonal in x_{t-1}'s frame; x, y rotate into the world, theta does not.
    const auto s = ctx.motion->sigmas(ctx.u);
    const double c = std::cos(prev.theta), sn = std::sin(prev.theta);
    Eigen::Matrix3d r = Eigen::Matrix3d::Identity();
    r(0, 0) = c;
    r(0, 1) = -sn;
    r(1, 0) = sn;
    r(1, 1) = c;
    const Eigen::Vector3d d(s.x * s.x, s.y * s.y, s.theta * s.theta);
    return r * d.asDiagonal() * r.transpose();
}

void AnnealedProposal::propose(const filter::StepContext& ctx, filter::Particle& p,
                               filter::Random& rng) const {
    filter::ProposalInfo& info = p.info;
    std::vector<Draw> draws(static_cast<std::size_t>(std::max(1, p_.draws)));
    const filter::MotionModel::Density log_motion = ctx.motionOf(p);
    const auto motionStep = [&] {
        // E11, alpha = 1: motion-model draws weighted by L alone.
        for (Draw& d : draws) {
            d.pose = ctx.motion->sample(p.prev_pose, ctx.u, rng);
            d.log_w = ctx.logLikelihood(p, d.pose);
            d.log_target = d.log_w + log_motion(d.pose);
        }
        keep(draws, p, rng);
        info.alpha = 1.0;
    };
    if (p_.schedule == AlphaSchedule::Constant && p_.alpha >= 1.0) {
        motionStep();
        return;
    }

    // E4-E5: predict with the motion mean, then climb the likelihood from there.
    const Pose2 x_pred = p.prev_pose.oplus(ctx.u);
    const MatchResult m = p_.matcher == Matcher::Icp
                              ? icp_.match(*ctx.observation, p.map, *ctx.points, x_pred)
                              : matcher_.match(*ctx.observation, p.map, *ctx.points, x_pred);
    info.match_quality = m.quality;
    info.match_failed = failed(m);
    info.has_match = !info.match_failed;
    info.match = m.pose;
    info.region_linear = p_.grid_lrange;
    info.region_angular = p_.grid_arange;
    const double alpha = info.match_failed ? 1.0 : scheduleAlpha(m.quality, ctx.k);
    if (alpha >= 1.0) {
        motionStep();
        return;
    }

    PoseGaussian q;
    double log_eta = 0.0;
    if (p_.form == ProposalForm::Linear) {
        q = targetGaussian(ctx, p, m.pose, true, log_eta);
    } else {
        // E14: N(x'; Sigma_u)^alpha N(x_hat; Sigma_z)^(1-alpha), in coordinates relative to x'.
        const PoseGaussian gz = targetGaussian(ctx, p, m.pose, false, log_eta);
        if (gz.valid()) {
            const Eigen::Matrix3d iu = motionCovWorld(ctx, p.prev_pose).inverse();
            const Eigen::Matrix3d iz = gz.cov().inverse();
            const Eigen::Matrix3d lambda = alpha * iu + (1.0 - alpha) * iz;
            const Eigen::Matrix3d cov = lambda.inverse();
            const Eigen::Vector3d v_hat(m.pose.x - x_pred.x, m.pose.y - x_pred.y,
                                        wrapAngle(m.pose.theta - x_pred.theta));
            const Eigen::Vector3d mv = cov * ((1.0 - alpha) * iz * v_hat);
            q = PoseGaussian({x_pred.x + mv(0), x_pred.y + mv(1), wrapAngle(x_pred.theta + mv(2))},
                             0.5 * (cov + cov.transpose()));
        }
    }
    if (!q.valid()) {
        motionStep();
        return;
    }

    for (Draw& d : draws) {
        const bool from_motion = p_.form == ProposalForm::Linear && rng.uniform() < alpha;
        d.pose = from_motion ? ctx.motion->sample(p.prev_pose, ctx.u, rng) : q.sample(rng);
        const double log_l = ctx.logLikelihood(p, d.pose);
        const double log_mot = log_motion(d.pose);
        const double log_q = q.logDensity(d.pose);
        // E10 for the linear mixture; E14's weight tau / N(m, Lambda^-1) for the bridge.
        d.log_w = p_.form == ProposalForm::Linear ? logMixtureWeight(log_l, log_mot, log_q, alpha)
                                                  : log_l + log_mot - log_q;
        d.log_target = log_l + log_mot;
    }
    keep(draws, p, rng);
    info.alpha = alpha;
    info.has_gaussian = true;
    info.mean = q.mean();
    info.cov = q.cov();
}

bool AnnealedProposal::refine(const filter::StepContext& ctx, const filter::Particle& p,
                              Pose2& pose) const {
    if (!p_.track_skipped || !ctx.points || ctx.points->size() == 0) return false;
    // The mode of this scan's target (E3) from the last update: L(x) p(x | x_t, u). The motion
    // term holds the pose where the scan says little (along a corridor), so accurate odometry
    // is not traded for the likelihood field's cell steps.
    const filter::MotionModel::Density log_motion = ctx.motion->density(p.pose, ctx.u);
    const auto prior = [&](const Pose2& x) { return log_motion(x); };
    const MatchResult m = matcher_.match(*ctx.observation, p.map, *ctx.points, pose, prior);
    if (failed(m)) return false;
    pose = m.pose;
    return true;
}

void AnnealedProposal::endStep(const filter::StepContext& /*ctx*/,
                               std::vector<filter::Particle>& particles, filter::StepStats& stats) {
    // Means over the particles that report them. match_failures is counted by RbpfEngine from
    // p.info after this call; counting it here as well would double it.
    double a = 0.0, q = 0.0;
    std::size_t na = 0, nq = 0;
    for (const auto& p : particles) {
        if (std::isfinite(p.info.alpha)) {
            a += p.info.alpha;
            ++na;
        }
        if (std::isfinite(p.info.match_quality)) {
            q += p.info.match_quality;
            ++nq;
        }
    }
    using Kind = filter::Diagnostic::Kind;
    if (na) stats.set(diag::kAlphaMean, a / static_cast<double>(na), Kind::Mean);
    if (nq) stats.set(diag::kMatchQualityMean, q / static_cast<double>(nq), Kind::Mean);
}

}  // namespace rbpf::annealed_ga
