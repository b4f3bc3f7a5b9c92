#include "RoomWorld.h"

#include <rbpf/annealed_ga/AnnealedProposal.h>
#include <rbpf/annealed_ga/Diagnostics.h>
#include <rbpf/annealed_ga/GaResampler.h>
#include <rbpf/filter/Weights.h>

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <vector>

namespace rbpf::annealed_ga {
namespace {

using test::RoomContext;
using test::roomGrid;
using test::roomParticle;

const Pose2 kTruePrev{1.2, 1.4, 0.3};
const Pose2 kU{0.3, 0.0, 0.05};

/// A population after the annealed proposal: particles spread around the truth, each with its
/// own weight, then normalised as the engine does.
struct Population {
    std::vector<filter::Particle> particles;
    std::vector<double> weights;
    double n_eff = 0.0;
};

Population makePopulation(const RoomContext& room, std::size_t n, std::uint64_t seed) {
    const map::TiledGrid grid = roomGrid();
    const AnnealedProposal q{ProposalParams{}};
    filter::Random spread(seed);
    Population pop;
    for (std::size_t i = 0; i < n; ++i) {
        filter::Particle p = roomParticle(
            {kTruePrev.x + spread.normal(0, 0.15), kTruePrev.y + spread.normal(0, 0.15),
             kTruePrev.theta + spread.normal(0, 0.08)},
            grid);
        p.ancestor = i;
        filter::Random rng = filter::Random::stream(seed, 1, i);
        q.propose(room.ctx, p, rng);
        pop.particles.push_back(p);
    }
    std::vector<double> lw;
    for (const auto& p : pop.particles) lw.push_back(p.log_weight);
    pop.weights = filter::normaliseLogWeights(lw, pop.n_eff);
    return pop;
}

bool samePose(const Pose2& a, const Pose2& b) {
    return a.x == b.x && a.y == b.y && a.theta == b.theta;
}

TEST(GaResampler, ModePKeepsTheBestAndReplacesOnlyLow) {
    RoomContext room(kTruePrev.oplus(kU), kU);
    for (bool after : {false, true}) {
        for (std::uint64_t seed = 1; seed <= 20; ++seed) {
            Population pop = makePopulation(room, 16, seed);
            ASSERT_LT(pop.n_eff, 8.0) << "seed " << seed;
            const std::size_t best =
                std::max_element(pop.weights.begin(), pop.weights.end()) - pop.weights.begin();
            const filter::Particle best_before = pop.particles[best];
            const std::vector<filter::Particle> before = pop.particles;
            GaParams gp;
            gp.mode = GaMode::P;
            gp.resample_after_ga = after;
            GaResampler r(gp);
            filter::StepStats stats;
            filter::Random rng(seed);
            r.resample(room.ctx, pop.particles, pop.weights, pop.n_eff, rng, stats);
            ASSERT_EQ(pop.particles.size(), 16u);
            EXPECT_EQ(stats.diagnostic(diag::kGaRound), 1.0);
            EXPECT_EQ(stats.resampled, after);
            EXPECT_GT(stats.diagnostic(diag::kClassHigh), 0.0);
            EXPECT_GT(stats.diagnostic(diag::kClassLow), 0.0);
            EXPECT_EQ(stats.diagnostic(diag::kClassHigh) + stats.diagnostic(diag::kClassMedium) +
                          stats.diagnostic(diag::kClassLow),
                      16.0);
            // Elitism: the best particle is still there, pose and ancestry unchanged.
            bool found = false;
            for (const auto& p : pop.particles)
                found |= samePose(p.pose, best_before.pose) && p.ancestor == best_before.ancestor;
            EXPECT_TRUE(found) << "seed " << seed << " after " << after;
            if (!after) {
                EXPECT_TRUE(samePose(pop.particles[best].pose, best_before.pose));
                std::size_t replaced = 0;
                for (std::size_t i = 0; i < 16; ++i) {
                    const auto cls = pop.particles[i].weight_class;
                    if (cls != filter::WeightClass::Low) {
                        EXPECT_TRUE(samePose(pop.particles[i].pose, before[i].pose));
                        continue;
                    }
                    ++replaced;
                    // A child of an H parent: its ancestry and map come from that parent.
                    const std::size_t h = pop.particles[i].ancestor;
                    EXPECT_EQ(pop.particles[h].weight_class, filter::WeightClass::High);
                    EXPECT_TRUE(samePose(pop.particles[i].prev_pose, before[h].prev_pose));
                    EXPECT_NE(pop.particles[i].origin, filter::ParticleOrigin::Proposal);
                }
                EXPECT_EQ(static_cast<double>(replaced), stats.diagnostic(diag::kClassLow));
                EXPECT_LE(stats.diagnostic(diag::kCrossovers), stats.diagnostic(diag::kClassLow));
            }
        }
    }
}

TEST(GaResampler, EmptyLowClassFallsBackToSystematic) {
    // One heavy particle, all others just above c_L / N: N_eff < N/2 but L is empty (E18).
    RoomContext room(kTruePrev.oplus(kU), kU);
    Population pop = makePopulation(room, 10, 3);
    std::vector<double> w(10, 0.051);
    w[4] = 1.0 - 9 * 0.051;
    double sq = 0.0;
    for (double v : w) sq += v * v;
    GaParams mode_p;
    mode_p.mode = GaMode::P;
    GaResampler r{mode_p};
    filter::StepStats stats;
    filter::Random rng(5);
    r.resample(room.ctx, pop.particles, w, 1.0 / sq, rng, stats);
    EXPECT_TRUE(stats.resampled);
    EXPECT_TRUE(std::isnan(stats.diagnostic(diag::kGaRound)));
    EXPECT_EQ(stats.diagnostic(diag::kClassLow), 0.0);
    for (const auto& p : pop.particles) EXPECT_EQ(p.log_weight, 0.0);
}

TEST(GaResampler, NoActionAboveTheThreshold) {
    RoomContext room(kTruePrev.oplus(kU), kU);
    Population pop = makePopulation(room, 10, 3);
    GaResampler r{GaParams{}};
    filter::StepStats stats;
    filter::Random rng(5);
    r.resample(room.ctx, pop.particles, pop.weights, 5.0, rng, stats);
    EXPECT_FALSE(stats.resampled);
    EXPECT_TRUE(std::isnan(stats.diagnostic(diag::kGaRound)));
}

TEST(GaResampler, ModeSResamplesAndMovesWithUniformWeights) {
    RoomContext room(kTruePrev.oplus(kU), kU);
    double proposals = 0, accepts = 0;
    for (std::uint64_t seed = 1; seed <= 10; ++seed) {
        Population pop = makePopulation(room, 20, seed);
        GaParams gp;
        gp.mode = GaMode::S;
        GaResampler r(gp);
        filter::StepStats stats;
        filter::Random rng(seed);
        r.resample(room.ctx, pop.particles, pop.weights, pop.n_eff, rng, stats);
        EXPECT_TRUE(stats.resampled);
        EXPECT_EQ(stats.diagnostic(diag::kGaRound), 1.0);
        EXPECT_LE(stats.diagnostic(diag::kMhAccepts), stats.diagnostic(diag::kMhProposals));
        proposals += stats.diagnostic(diag::kMhProposals);
        accepts += stats.diagnostic(diag::kMhAccepts);
        for (const auto& p : pop.particles) {
            EXPECT_EQ(p.log_weight, 0.0);
            // MH keeps tau of the particle's own ancestry consistent with its pose.
            EXPECT_NEAR(p.info.log_target, room.ctx.logTarget(p, p.pose), 1e-9);
        }
    }
    EXPECT_GT(proposals, 0.0);
    EXPECT_GT(accepts, 0.0);
}

}  // namespace
}  // namespace rbpf::annealed_ga
