#include "RoomWorld.h"

#include <rbpf/annealed_ga/AnnealedProposal.h>

#include <Eigen/LU>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <vector>

namespace rbpf::annealed_ga {
namespace {

using test::RoomContext;
using test::roomGrid;
using test::roomParticle;

const Pose2 kTruePrev{1.2, 1.4, 0.3};
const Pose2 kU{0.3, 0.0, 0.05};

/// The paper's proposal (one draw per particle, as E10-E11 are written) at a constant alpha.
ProposalParams constantAlpha(double alpha) {
    ProposalParams p;
    p.schedule = AlphaSchedule::Constant;
    p.alpha = alpha;
    p.draws = 1;
    return p;
}

/// Runs propose() on a fresh copy of `p0` with stream (seed, step, draw); returns the particle.
filter::Particle proposeOnce(const AnnealedProposal& q, const filter::StepContext& ctx,
                             const filter::Particle& p0, std::uint64_t draw) {
    filter::Particle p = p0;
    filter::Random rng = filter::Random::stream(11, 1, draw);
    q.propose(ctx, p, rng);
    return p;
}

TEST(AnnealedProposal, GridHas125SamplesAndCellVolume) {
    const AnnealedProposal q{ProposalParams{}};
    EXPECT_EQ(q.sampleGrid({0, 0, 0}).size(), 125u);
    EXPECT_DOUBLE_EQ(q.gridCellVolume(), 0.025 * 0.025 * 0.025);
}

TEST(AnnealedProposal, HillClimbFindsTheTruePose) {
    const Pose2 truth = kTruePrev.oplus(kU);
    RoomContext room(truth, kU);
    const map::TiledGrid grid = roomGrid();
    const AnnealedProposal q{ProposalParams{}};
    const Pose2 start{truth.x + 0.08, truth.y - 0.06, truth.theta + 0.04};
    const MatchResult m = q.matcher().match(room.field, grid, room.points, start);
    std::printf("match: (%.3f %.3f %.3f) vs truth (%.3f %.3f %.3f), quality %.3f, %d evals\n",
                m.pose.x, m.pose.y, m.pose.theta, truth.x, truth.y, truth.theta, m.quality,
                m.evaluations);
    EXPECT_LT(std::hypot(m.pose.x - truth.x, m.pose.y - truth.y), 0.04);
    EXPECT_LT(std::fabs(wrapAngle(m.pose.theta - truth.theta)), 0.02);
    EXPECT_GT(m.quality, 0.6);
    EXPECT_GE(m.log_l, room.field.logLikelihood(grid, room.points, start));
}

TEST(AnnealedProposal, IcpFindsTheTruePoseAndDrivesTheProposalWhenChosen) {
    const Pose2 truth = kTruePrev.oplus(kU);
    RoomContext room(truth, kU);
    const map::TiledGrid grid = roomGrid();
    const IcpMatcher icp;
    const Pose2 start{truth.x + 0.08, truth.y - 0.06, truth.theta + 0.04};
    const MatchResult m = icp.match(room.field, grid, room.points, start);
    std::printf("icp: (%.3f %.3f %.3f) vs truth (%.3f %.3f %.3f), quality %.3f, %d iterations\n",
                m.pose.x, m.pose.y, m.pose.theta, truth.x, truth.y, truth.theta, m.quality,
                m.evaluations);
    EXPECT_LT(std::hypot(m.pose.x - truth.x, m.pose.y - truth.y), 0.05);  // to cell centres
    EXPECT_LT(std::fabs(wrapAngle(m.pose.theta - truth.theta)), 0.02);
    EXPECT_GT(m.quality, 0.6);
    EXPECT_GT(m.evaluations, 0);
    EXPECT_DOUBLE_EQ(m.log_l, room.field.logLikelihood(grid, room.points, m.pose));
    // Nothing to align with: the start comes back, with quality 0 (a failed match).
    const map::TiledGrid empty(0.05);
    const MatchResult none = icp.match(room.field, empty, room.points, start);
    EXPECT_EQ(none.pose.x, start.x);
    EXPECT_EQ(none.quality, 0.0);

    // matcher = icp: the proposal's match is ICP's from x' (the particle at the true previous
    // pose, so x' is the truth), and the draw stays near it.
    ProposalParams params = constantAlpha(0.0);
    params.matcher = Matcher::Icp;
    const AnnealedProposal q{params};
    const filter::Particle p = proposeOnce(q, room.ctx, roomParticle(kTruePrev, grid), 5);
    const MatchResult direct = icp.match(room.field, grid, room.points, kTruePrev.oplus(kU));
    EXPECT_FALSE(p.info.match_failed);
    EXPECT_EQ(p.info.match.x, direct.pose.x);
    EXPECT_EQ(p.info.match.theta, direct.pose.theta);
    EXPECT_LT(std::hypot(p.pose.x - truth.x, p.pose.y - truth.y), 0.06);
}

TEST(AnnealedProposal, RefineMatchesASkippedScanOnlyWhenAsked) {
    const Pose2 truth = kTruePrev.oplus(kU);
    RoomContext room(truth, kU);
    const filter::Particle p = roomParticle(kTruePrev, roomGrid());
    const Pose2 guess{truth.x + 0.08, truth.y - 0.06, truth.theta + 0.04};

    ProposalParams on;
    on.track_skipped = true;
    const AnnealedProposal q_on{on};
    EXPECT_TRUE(q_on.refines());
    Pose2 x = guess;
    ASSERT_TRUE(q_on.refine(room.ctx, p, x));
    // E5's climb from the guess, on log L + log p(x | x_t, u): x_t is p.pose, u the odometry.
    const auto prior = [&](const Pose2& y) { return room.motion.logDensity(y, p.pose, kU); };
    const MatchResult m = q_on.matcher().match(room.field, p.map, room.points, guess, prior);
    EXPECT_EQ(x.x, m.pose.x);
    EXPECT_EQ(x.y, m.pose.y);
    EXPECT_EQ(x.theta, m.pose.theta);
    EXPECT_LT(std::hypot(x.x - truth.x, x.y - truth.y), 0.04);
    EXPECT_LT(std::fabs(wrapAngle(x.theta - truth.theta)), 0.02);

    // Where the scan says nothing (an empty map) the motion term alone moves the guess to
    // x_t (+) u; a climb on L alone would not move at all.
    ProposalParams blind = on;
    blind.min_quality = 0.0;
    const filter::Particle featureless = roomParticle(kTruePrev, map::TiledGrid(0.05));
    Pose2 w = guess;
    ASSERT_TRUE(AnnealedProposal{blind}.refine(room.ctx, featureless, w));
    EXPECT_LT(std::hypot(w.x - truth.x, w.y - truth.y), 0.005);
    EXPECT_LT(std::fabs(wrapAngle(w.theta - truth.theta)), 0.005);
    const MatchResult flat = q_on.matcher().match(room.field, featureless.map, room.points, guess);
    EXPECT_EQ(flat.pose.x, guess.x);
    EXPECT_EQ(flat.pose.theta, guess.theta);

    // A scan that does not fit (q < q_min everywhere near the guess) leaves the guess alone.
    const Pose2 lost{truth.x + 1.5, truth.y + 1.0, truth.theta + 2.0};
    RoomContext elsewhere(lost, kU);
    ProposalParams strict = on;
    strict.min_quality = 0.95;
    Pose2 y = guess;
    EXPECT_FALSE(AnnealedProposal{strict}.refine(elsewhere.ctx, p, y));
    EXPECT_EQ(y.x, guess.x);
    EXPECT_EQ(y.theta, guess.theta);

    // Off (the default): never moves a pose, and the engine is told not to ask.
    const AnnealedProposal q_off{ProposalParams{}};
    EXPECT_FALSE(q_off.refines());
    Pose2 z = guess;
    EXPECT_FALSE(q_off.refine(room.ctx, p, z));
    EXPECT_EQ(z.x, guess.x);
    EXPECT_EQ(z.y, guess.y);
    EXPECT_EQ(z.theta, guess.theta);
}

TEST(AnnealedProposal, AlphaOneIsTheSirWeightExactly) {
    // E11, alpha = 1: log w_t = log w_{t-1} + log L(x).
    RoomContext room(kTruePrev.oplus(kU), kU);
    const map::TiledGrid grid = roomGrid();
    const AnnealedProposal q{constantAlpha(1.0)};
    for (std::uint64_t i = 0; i < 20; ++i) {
        filter::Particle p0 = roomParticle({kTruePrev.x + 0.01 * i, kTruePrev.y, 0.3}, grid);
        p0.log_weight = -2.5;
        const filter::Particle p = proposeOnce(q, room.ctx, p0, i);
        EXPECT_EQ(p.log_weight, -2.5 + room.ctx.logLikelihood(p, p.pose));
        EXPECT_EQ(p.info.alpha, 1.0);
    }
}

TEST(AnnealedProposal, FailedMatchFallsBackToTheMotionModel) {
    // An empty map gives quality 0 < q_min: alpha = 1 and the SIR weight, whatever the schedule.
    RoomContext room(kTruePrev.oplus(kU), kU);
    const map::TiledGrid empty(0.05);
    const AnnealedProposal q{constantAlpha(0.02)};
    const filter::Particle p = proposeOnce(q, room.ctx, roomParticle(kTruePrev, empty), 3);
    EXPECT_TRUE(p.info.match_failed);
    EXPECT_EQ(p.info.alpha, 1.0);
    EXPECT_FALSE(p.info.has_gaussian);
    EXPECT_EQ(p.log_weight, room.ctx.logLikelihood(p, p.pose));
}

TEST(AnnealedProposal, AlphaZeroGivesTheGrisettiWeightUpToACommonConstant) {
    // E11, alpha = 0: w_t = tau(x) / N(x; mu, Sigma), whose mean over draws is int tau ~ eta Delta.
    // Particles differ in x_{t-1}, so their eta (and weights) differ by several units of log:
    // the weights must follow log eta, up to one constant shared by all particles.
    // A finer K grid than the default, so that eta Delta is a good Riemann sum of int tau.
    RoomContext room(kTruePrev.oplus(kU), kU);
    const map::TiledGrid grid = roomGrid();
    ProposalParams pp = constantAlpha(0.0);
    pp.grid_lstep = pp.grid_astep = 0.0125;
    const AnnealedProposal q{pp};
    const std::vector<Pose2> offsets = {{0, 0, 0},         {0.04, 0, 0}, {0, -0.05, 0},
                                        {0.08, 0.03, 0},   {0, 0, 0.03}, {-0.1, 0.05, 0},
                                        {0.03, 0.1, -0.02}};
    std::vector<double> diff;
    double eta_min = 1e300, eta_max = -1e300;
    for (const Pose2& o : offsets) {
        const filter::Particle p0 =
            roomParticle({kTruePrev.x + o.x, kTruePrev.y + o.y, kTruePrev.theta + o.theta}, grid);
        constexpr int kDraws = 200;
        double lme = -1e300;
        for (int d = 0; d < kDraws; ++d) {
            const filter::Particle p = proposeOnce(q, room.ctx, p0, 1000 + d);
            ASSERT_FALSE(p.info.match_failed);
            ASSERT_EQ(p.info.alpha, 0.0);
            lme = logSumExp(lme, p.log_weight);
        }
        lme -= std::log(static_cast<double>(kDraws));
        // eta of the same Gaussian construction, from the match the proposal made.
        const filter::Particle p = proposeOnce(q, room.ctx, p0, 0);
        const MatchResult m =
            q.matcher().match(room.field, grid, room.points, p0.prev_pose.oplus(kU));
        double log_eta = 0.0;
        q.targetGaussian(room.ctx, p, m.pose, true, log_eta);
        diff.push_back(lme - log_eta);
        eta_min = std::min(eta_min, log_eta);
        eta_max = std::max(eta_max, log_eta);
        std::printf("log eta %.3f  log mean w %.3f  difference %.3f (log Delta %.3f)\n", log_eta,
                    lme, lme - log_eta, std::log(q.gridCellVolume()));
    }
    EXPECT_GT(eta_max - eta_min, 3.0) << "the particles must differ for the test to mean much";
    // The common constant is log Delta (E11): mean w = int tau ~ eta Delta for every particle.
    for (double d : diff) EXPECT_NEAR(d, std::log(q.gridCellVolume()), 0.4);
}

TEST(AnnealedProposal, KeepOneDrawPicksInProportionToTheWeights) {
    // Weights 1 : 2 : 0 : 3 : 4, far below exp(0) so that a naive exp() would underflow.
    const double ninf = -std::numeric_limits<double>::infinity();
    const std::vector<double> log_w = {std::log(1.0) - 800, std::log(2.0) - 800, ninf,
                                       std::log(3.0) - 800, std::log(4.0) - 800};
    filter::Random rng(7);
    constexpr int kPicks = 40000;
    std::vector<int> count(log_w.size(), 0);
    double log_mean = 0.0;
    for (int i = 0; i < kPicks; ++i) ++count[keepOneDraw(log_w, rng, log_mean)];
    EXPECT_NEAR(log_mean, std::log(10.0 / 5.0) - 800, 1e-9);
    EXPECT_EQ(count[2], 0) << "a draw of weight 0 is never kept";
    double chi2 = 0.0;
    const double share[] = {0.1, 0.2, 0.0, 0.3, 0.4};
    for (std::size_t j = 0; j < log_w.size(); ++j) {
        if (share[j] == 0.0) continue;
        const double e = share[j] * kPicks;
        chi2 += (count[j] - e) * (count[j] - e) / e;
    }
    EXPECT_LT(chi2, 16.27) << "chi-square, 3 degrees of freedom, p = 0.001";

    // One draw: index 0, its own weight, and the random stream untouched (draws = 1 is the
    // paper's filter, draw for draw).
    filter::Random a(3), b(3);
    EXPECT_EQ(keepOneDraw({-5.5}, a, log_mean), 0u);
    EXPECT_EQ(log_mean, -5.5);
    EXPECT_EQ(a.next(), b.next());
    // No weight anywhere: the first draw, and a mean weight of 0 (log -inf).
    EXPECT_EQ(keepOneDraw({ninf, ninf}, a, log_mean), 0u);
    EXPECT_EQ(log_mean, ninf);
}

TEST(AnnealedProposal, ManyDrawsKeepTheWeightUnbiasedAndKeepPosesWhereTheTargetIsHigh) {
    // alpha = 0.6: most single draws come from the motion model, far from the scan's peak, so
    // one draw's weight ranges over many units of log. With 16 draws per particle the weight
    // is their mean: still an unbiased estimate of int tau (about eta Delta, as for alpha = 0
    // above), with far less spread, and the kept pose lies where tau is high.
    const Pose2 truth = kTruePrev.oplus(kU);
    RoomContext room(truth, kU);
    const map::TiledGrid grid = roomGrid();
    const filter::Particle p0 = roomParticle({kTruePrev.x + 0.04, kTruePrev.y, 0.3}, grid);
    struct Summary {
        double log_mean_w, sd_log_w, mean_log_target;
    };
    const auto run = [&](int draws) {
        ProposalParams pp = constantAlpha(0.6);
        pp.grid_lstep = pp.grid_astep = 0.0125;
        pp.draws = draws;
        const AnnealedProposal q{pp};
        constexpr int kRuns = 400;
        double lme = -1e300, sum = 0.0, sum2 = 0.0, target = 0.0;
        for (int d = 0; d < kRuns; ++d) {
            const filter::Particle p = proposeOnce(q, room.ctx, p0, 5000 + d);
            EXPECT_NEAR(p.info.log_target, room.ctx.logTarget(p, p.pose), 1e-9);
            lme = logSumExp(lme, p.log_weight);
            sum += p.log_weight;
            sum2 += p.log_weight * p.log_weight;
            target += p.info.log_target;
        }
        const double n = kRuns;
        return Summary{lme - std::log(n), std::sqrt(std::max(0.0, sum2 / n - sum * sum / n / n)),
                       target / n};
    };
    ProposalParams fine = constantAlpha(0.6);
    fine.grid_lstep = fine.grid_astep = 0.0125;
    const AnnealedProposal q{fine};
    const MatchResult m = q.matcher().match(room.field, grid, room.points, p0.prev_pose.oplus(kU));
    double log_eta = 0.0;
    q.targetGaussian(room.ctx, p0, m.pose, true, log_eta);
    const double log_int_tau = log_eta + std::log(q.gridCellVolume());

    const Summary one = run(1), many = run(16);
    std::printf(
        "log int tau ~ %.3f; 1 draw: log mean w %.3f, sd %.3f, mean log tau %.2f; 16 "
        "draws: %.3f, sd %.3f, mean log tau %.2f\n",
        log_int_tau, one.log_mean_w, one.sd_log_w, one.mean_log_target, many.log_mean_w,
        many.sd_log_w, many.mean_log_target);
    EXPECT_NEAR(many.log_mean_w, log_int_tau, 0.4);
    EXPECT_NEAR(one.log_mean_w, log_int_tau, 0.6);
    EXPECT_LT(many.sd_log_w, 0.25 * one.sd_log_w);
    EXPECT_GT(many.mean_log_target, one.mean_log_target + 3.0);
}

TEST(AnnealedProposal, MixtureWeightLimits) {
    // E10 / E11 on the formula alone.
    EXPECT_EQ(logMixtureWeight(-3.0, 1.0, 2.0, 1.0), -3.0);
    EXPECT_NEAR(logMixtureWeight(-3.0, 1.0, 2.0, 0.0), -3.0 + 1.0 - 2.0, 1e-12);
    const double a = 0.3;
    EXPECT_NEAR(logMixtureWeight(-3.0, 1.0, 2.0, a),
                -3.0 + 1.0 - std::log(a * std::exp(1.0) + (1 - a) * std::exp(2.0)), 1e-12);
}

TEST(AnnealedProposal, QualityScheduleSpansAlphaMinToMax) {
    const AnnealedProposal q{ProposalParams{}};
    EXPECT_DOUBLE_EQ(q.scheduleAlpha(1.0, 5), 0.02);
    EXPECT_DOUBLE_EQ(q.scheduleAlpha(0.0, 5), 0.6);
    ProposalParams c;
    c.schedule = AlphaSchedule::Cooling;
    const AnnealedProposal cool{c};
    EXPECT_NEAR(cool.scheduleAlpha(0.5, 2), 0.6 * 0.81, 1e-12);
    EXPECT_DOUBLE_EQ(cool.scheduleAlpha(0.5, 200), 0.02);
}

TEST(AnnealedProposal, SamplesStayNearTheMatchAndFillTheInfo) {
    const Pose2 truth = kTruePrev.oplus(kU);
    RoomContext room(truth, kU);
    const map::TiledGrid grid = roomGrid();
    for (const auto form : {ProposalForm::Linear, ProposalForm::Geometric}) {
        ProposalParams pp = constantAlpha(0.02);
        pp.form = form;
        const AnnealedProposal q{pp};
        const filter::Particle p0 = roomParticle({kTruePrev.x + 0.06, kTruePrev.y, 0.3}, grid);
        for (std::uint64_t d = 0; d < 10; ++d) {
            const filter::Particle p = proposeOnce(q, room.ctx, p0, d);
            ASSERT_TRUE(p.info.has_gaussian);
            EXPECT_EQ(p.info.alpha, 0.02);
            EXPECT_TRUE(std::isfinite(p.log_weight));
            EXPECT_NEAR(p.info.log_target, room.ctx.logTarget(p, p.pose), 1e-9);
            EXPECT_GT(p.info.cov.determinant(), 0.0);
            EXPECT_LT(std::hypot(p.pose.x - truth.x, p.pose.y - truth.y), 0.25);
        }
    }
}

}  // namespace
}  // namespace rbpf::annealed_ga
