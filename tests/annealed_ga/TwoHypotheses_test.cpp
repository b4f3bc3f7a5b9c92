// annealed-ga's weighting where two hypotheses are equally good: a room that looks the same
// after a half turn about its centre, half the particles on the true track and half on its
// mirror image. With the proposal's weights tempered as RbpfEngine does (cessTemperingExponent at
// annealed-ga's default temper_cess), both hypotheses must keep their particles and a fair share
// of the weight, with fewer resamplings than untempered weights need (over ten seeds).
#include "RoomWorld.h"

#include <rbpf/annealed_ga/AnnealedGaParams.h>
#include <rbpf/annealed_ga/AnnealedProposal.h>
#include <rbpf/filter/Weights.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <utility>
#include <vector>

namespace rbpf::annealed_ga {
namespace {

using test::RoomContext;
using test::roomGrid;
using test::roomParticle;
using test::symmetricRoomSegments;

/// The pose a half turn about the room's centre (2, 1.5) away.
Pose2 mirrored(const Pose2& p) { return {4.0 - p.x, 3.0 - p.y, wrapAngle(p.theta + M_PI)}; }

struct Outcome {
    int resamplings = 0;
    double mirror_weight = 0.0;  ///< the mirror hypothesis's share of the weight at the end
    std::size_t on_truth = 0, on_mirror = 0, lost = 0;  ///< particles near each track at the end
};

/// N particles, half on the true track and half on its mirror image, through `updates` updates
/// of the annealed proposal on the symmetric room's map; the increments tempered to a conditional
/// ESS of `temper_cess` N (0: untempered), systematic resampling when N_eff < N / 2; random
/// streams of `seed`.
Outcome run(std::size_t n, int updates, double temper_cess, std::uint64_t seed) {
    const Pose2 start{0.8, 0.7, 0.2};
    const Pose2 u{0.05, 0.0, 0.02};  // one cell per update, as the default update schedule
    const map::TiledGrid grid = roomGrid(0.05, symmetricRoomSegments());
    const AnnealedProposal q{ProposalParams{}};
    std::vector<filter::Particle> particles;
    for (std::size_t i = 0; i < n; ++i)
        particles.push_back(roomParticle(i < n / 2 ? start : mirrored(start), grid));
    std::vector<double> log_w(n, 0.0);
    Outcome out;
    Pose2 truth = start;
    for (int k = 1; k <= updates; ++k) {
        truth = truth.oplus(u);
        RoomContext room(truth, u, {}, {}, symmetricRoomSegments());
        room.ctx.k = static_cast<std::size_t>(k);
        std::vector<double> inc(n);
        for (std::size_t i = 0; i < n; ++i) {
            filter::Particle& p = particles[i];
            p.prev_pose = p.pose;
            p.log_weight = 0.0;
            filter::Random rng = filter::Random::stream(seed, static_cast<std::uint64_t>(k), i);
            q.propose(room.ctx, p, rng);
            inc[i] = p.log_weight;
        }
        const double g = filter::cessTemperingExponent(log_w, inc, temper_cess);
        for (std::size_t i = 0; i < n; ++i) log_w[i] += g * inc[i];
        double n_eff = 0.0;
        const std::vector<double> w = filter::normaliseLogWeights(log_w, n_eff);
        if (n_eff < 0.5 * static_cast<double>(n)) {
            filter::Random rng =
                filter::Random::stream(seed, static_cast<std::uint64_t>(k), ~std::uint64_t{0});
            std::vector<filter::Particle> copies;
            for (std::size_t j : filter::systematicIndices(w, rng)) copies.push_back(particles[j]);
            particles = std::move(copies);
            std::fill(log_w.begin(), log_w.end(), 0.0);
            ++out.resamplings;
        }
    }
    const Pose2 mirror = mirrored(truth);
    double unused = 0.0;
    const std::vector<double> w = filter::normaliseLogWeights(log_w, unused);
    for (std::size_t i = 0; i < n; ++i) {
        const Pose2& x = particles[i].pose;
        if (std::hypot(x.x - truth.x, x.y - truth.y) < 0.1) {
            ++out.on_truth;
        } else if (std::hypot(x.x - mirror.x, x.y - mirror.y) < 0.1) {
            ++out.on_mirror;
            out.mirror_weight += w[i];
        } else {
            ++out.lost;
        }
    }
    return out;
}

TEST(AnnealedGaWeights, TwoEquallyGoodHypothesesBothSurviveAndTemperingResamplesLess) {
    // A claim about the filter's behaviour, not one random path: ten seeds.
    constexpr std::size_t kN = 30;
    constexpr int kUpdates = 40;
    constexpr int kSeeds = 10;
    const double target = ParamSet(annealedGaParamSpecs()).getDouble("temper_cess");
    int resamplings_tempered = 0, resamplings_raw = 0;
    double skew_tempered = 0.0, skew_raw = 0.0;  // sums of |mirror weight - 0.5|
    for (std::uint64_t seed = 1; seed <= kSeeds; ++seed) {
        const Outcome tempered = run(kN, kUpdates, target, seed);
        const Outcome raw = run(kN, kUpdates, 0.0, seed);
        for (const auto& [name, o] :
             {std::pair{"tempered", tempered}, std::pair{"untempered", raw}})
            std::printf(
                "seed %d %s: %d resamplings in %d updates; %zu particles on the true track, %zu "
                "on the mirror (%.3f of the weight), %zu elsewhere\n",
                static_cast<int>(seed), name, o.resamplings, kUpdates, o.on_truth, o.on_mirror,
                o.mirror_weight, o.lost);
        // Every particle follows its own track: the scans say nothing to pull one across.
        EXPECT_EQ(tempered.lost, 0u) << "seed " << seed;
        // Both hypotheses keep a fair share of the particles and some of the weight.
        EXPECT_GE(tempered.on_truth, kN / 4) << "seed " << seed;
        EXPECT_GE(tempered.on_mirror, kN / 4) << "seed " << seed;
        EXPECT_GT(tempered.mirror_weight, 0.1) << "seed " << seed;
        EXPECT_LT(tempered.mirror_weight, 0.9) << "seed " << seed;
        resamplings_tempered += tempered.resamplings;
        resamplings_raw += raw.resamplings;
        skew_tempered += std::fabs(tempered.mirror_weight - 0.5);
        skew_raw += std::fabs(raw.mirror_weight - 0.5);
    }
    std::printf("resamplings %d tempered, %d untempered; mean |mirror weight - 0.5| %.3f, %.3f\n",
                resamplings_tempered, resamplings_raw, skew_tempered / kSeeds, skew_raw / kSeeds);
    // Tempering spreads each scan's evidence over the scans that follow: resampling, which is what
    // puts a hypothesis at risk, runs less often.
    EXPECT_LT(resamplings_tempered, resamplings_raw);
    // (The weight's split is not claimed to be nearer even than untempered weights keep it: over
    // these seeds it is not, 0.131 against 0.118 mean distance from an even split.)
}

}  // namespace
}  // namespace rbpf::annealed_ga
