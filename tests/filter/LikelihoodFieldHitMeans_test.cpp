// The hit-means option of the likelihood field (LikelihoodParams::hit_means, lf_hit_means):
// the distance from the point to the mean endpoint of the nearest occupied cell.
#include <rbpf/core/Params.h>
#include <rbpf/filter/BasicFilter.h>
#include <rbpf/filter/LikelihoodField.h>
#include <rbpf/filter/RbpfEngine.h>
#include <rbpf/filter/RbpfParams.h>
#include <rbpf/map/TiledGrid.h>

#include "LikelihoodByHand.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

using rbpf::Pose2;
using rbpf::filter::LikelihoodField;
using rbpf::filter::LikelihoodParams;
using rbpf::map::OccupancyUpdate;
using rbpf::map::TiledGrid;
using rbpf::test::nearestObstacle;
using rbpf::test::thrunTerm;

namespace {

constexpr double kRes = 0.05;

LikelihoodParams meansParams() {
    LikelihoodParams p;
    p.std_hit = 0.075;
    p.max_corr_dist = 0.3;
    p.hit_means = true;
    return p;
}

// One beam from `from` at `heading`, hitting at `range`.
void insertBeam(TiledGrid& g, double x, double y, double heading, double range) {
    const std::vector<float> ranges{static_cast<float>(range)};
    const std::vector<unsigned char> valid{1};
    g.insertScan({x, y, heading}, Pose2{}, ranges, valid, 0.0, 0.01, 20.0, 30.0, OccupancyUpdate{});
}

// A straight wall at x = wall_x, seen from the origin side by beams along +x.
TiledGrid wallAt(double wall_x) {
    TiledGrid g(kRes, true);
    for (int k = -60; k < 60; ++k) insertBeam(g, 0.0, 0.0101 * k + 0.003, 0.0, wall_x);
    return g;
}

}  // namespace

TEST(LikelihoodFieldHitMeans, WallBetweenCellCentresIsPlacedWhereTheEndpointsFell) {
    // x = 1.012 lies 13 mm left of the centre (1.025) of the wall cells. The endpoints in the
    // cell row y in [0.10, 0.15) are at y = 0.104 .. 0.144, their mean at 0.1242.
    const TiledGrid g = wallAt(1.012);
    const LikelihoodParams p = meansParams();
    const LikelihoodField means(p, kRes);
    LikelihoodParams centre_params = p;
    centre_params.hit_means = false;
    centre_params.subcell = true;
    const LikelihoodField centres(centre_params, kRes);
    for (const double x : {1.012, 0.95, 0.90, 1.04, 1.08}) {
        EXPECT_NEAR(means.pointTerm(g, x, 0.1242), thrunTerm(p, std::abs(x - 1.012)), 1e-6)
            << "x = " << x;
        EXPECT_NEAR(centres.pointTerm(g, x, 0.1242),
                    thrunTerm(p, std::hypot(x - 1.025, 0.125 - 0.1242)), 1e-6)
            << "x = " << x;
    }
    // The best placement of a scan of that wall is where it is, to the millimetre.
    rbpf::filter::ScanPoints pts;
    for (int k = -4; k <= 4; ++k) {
        pts.x.push_back(1.012);
        pts.y.push_back(0.1 * k + 0.02);
    }
    double best_x = 0, best = -1e9;
    for (int i = -30; i <= 30; ++i) {
        const double l = means.logLikelihood(g, pts, {0.001 * i, 0.0, 0.0});
        if (l > best) {
            best = l;
            best_x = 0.001 * i;
        }
    }
    EXPECT_NEAR(best_x, 0.0, 1.5e-3);
}

TEST(LikelihoodFieldHitMeans, MatchesBruteForceOnARandomMap) {
    TiledGrid g(kRes, true);
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> pos(-1.2, 1.2), ang(-M_PI, M_PI), len(0.2, 1.0);
    for (int k = 0; k < 150; ++k) insertBeam(g, pos(rng), pos(rng), ang(rng), len(rng));
    // A few cells made occupied by hand have no mean: their centre counts.
    for (int k = 0; k < 10; ++k)
        g.addLogOdds(static_cast<int>(pos(rng) / kRes), static_cast<int>(pos(rng) / kRes), 3.0,
                     5.0);
    const LikelihoodParams p = meansParams();
    const LikelihoodField lf(p, kRes);
    std::uniform_real_distribution<double> coord(-2.0, 2.0);
    int near = 0;
    for (int k = 0; k < 3000; ++k) {
        const double x = coord(rng), y = coord(rng);
        const double d = nearestObstacle(g, x, y);
        near += d < p.max_corr_dist;
        EXPECT_NEAR(lf.pointTerm(g, x, y), thrunTerm(p, d), 1e-6)
            << "at (" << x << ", " << y << "), d = " << d;
    }
    EXPECT_GT(near, 500) << "many points have an obstacle within range";
}

TEST(LikelihoodFieldHitMeans, DeclaredAsFilterParameterAndTheEngineMapsKeepMeans) {
    const auto specs = rbpf::filter::rbpfCommonParams();
    rbpf::ParamSet ps(specs);
    EXPECT_FALSE(rbpf::filter::fromParamSet(ps).likelihood.hit_means);
    ps.setFromText("lf_hit_means", "true", "filter.params.lf_hit_means");
    EXPECT_TRUE(rbpf::filter::fromParamSet(ps).likelihood.hit_means);
    for (const bool on : {false, true}) {
        rbpf::filter::EngineConfig c;
        c.particles = 3;
        c.params = rbpf::ParamSet(rbpf::filter::basicFilterParams());
        c.params.setFromText("lf_hit_means", on ? "true" : "false", "lf_hit_means");
        const auto engine = rbpf::filter::makeBasicEngine(c);
        const auto* rbpf_engine = dynamic_cast<const rbpf::filter::RbpfEngine*>(engine.get());
        ASSERT_NE(rbpf_engine, nullptr);
        for (const auto& particle : rbpf_engine->particles())
            EXPECT_EQ(particle.map.keepsHitMeans(), on);
    }
}
