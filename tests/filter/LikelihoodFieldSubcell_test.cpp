// The sub-cell option of the likelihood field (LikelihoodParams::subcell, parameter lf_subcell).
#include <rbpf/core/Params.h>
#include <rbpf/filter/LikelihoodField.h>
#include <rbpf/filter/RbpfParams.h>
#include <rbpf/map/TiledGrid.h>

#include "LikelihoodByHand.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <set>

using rbpf::Pose2;
using rbpf::filter::LikelihoodField;
using rbpf::filter::LikelihoodParams;
using rbpf::map::TiledGrid;
using rbpf::test::nearestObstacle;
using rbpf::test::thrunTerm;

namespace {

constexpr double kRes = 0.05;

LikelihoodParams params(bool subcell) {
    LikelihoodParams p;
    p.std_hit = 0.075;
    p.max_corr_dist = 0.3;
    p.subcell = subcell;
    return p;
}

}  // namespace

TEST(LikelihoodFieldSubcell, SingleObstacleGivesTheExactGaussianOfTheTrueDistance) {
    TiledGrid g(kRes);
    g.addLogOdds(20, 0, 2.0, 5.0);  // centre (1.025, 0.025)
    const LikelihoodParams p = params(true);
    const LikelihoodField lf(p, kRes);
    const double pts[][2] = {{1.025, 0.025}, {1.001, 0.049}, {0.93, 0.03}, {0.81, -0.07},
                             {1.2, 0.2},     {0.74, 0.02},   {1.30, 0.12}, {0.726, 0.025}};
    for (const auto& q : pts) {
        const double d = std::hypot(q[0] - 1.025, q[1] - 0.025);
        EXPECT_NEAR(lf.pointTerm(g, q[0], q[1]), thrunTerm(p, d), 1e-6)
            << "point (" << q[0] << ", " << q[1] << "), d = " << d;
    }
    // (0.93, 0.03) lies in cell 18, whose centre is 0.10 m from the obstacle: off, the term
    // is that of 0.10 m; on, that of the true 0.0951 m.
    const LikelihoodField off(params(false), kRes);
    EXPECT_NEAR(off.pointTerm(g, 0.93, 0.03), thrunTerm(p, 0.10), 1e-12);
    EXPECT_GT(lf.pointTerm(g, 0.93, 0.03), off.pointTerm(g, 0.93, 0.03) + 1e-3);
    // Just beyond max_corr_dist: the miss value, continuous with the inside.
    EXPECT_NEAR(lf.pointTerm(g, 1.025 - 0.301, 0.025), thrunTerm(p, 0.3), 1e-12);
    EXPECT_NEAR(lf.pointTerm(g, 1.025 - 0.2999, 0.025), thrunTerm(p, 0.2999), 1e-6);
    EXPECT_NEAR(lf.pointTerm(g, -40.0, 7.0), thrunTerm(p, 0.3), 1e-12) << "unknown space";
}

TEST(LikelihoodFieldSubcell, TermVariesContinuouslyOnAndIsPiecewiseConstantOff) {
    TiledGrid g(kRes);
    for (int cy = -10; cy < 10; ++cy) g.addLogOdds(20, cy, 2.0, 5.0);  // wall, centres x = 1.025
    const LikelihoodField on(params(true), kRes), off(params(false), kRes);
    // Walk towards the wall in 1 mm steps from x = 0.8005 to 1.0245 (in cells 16 .. 20).
    std::set<double> on_values, off_values;
    double prev_on = -1e9, prev_off = -1e9;
    for (int i = 0; i < 225; ++i) {
        const double x = 0.8005 + 0.001 * i, y = 0.0123;
        const double t_on = on.pointTerm(g, x, y), t_off = off.pointTerm(g, x, y);
        if (i > 0) {
            EXPECT_GT(t_on, prev_on) << "on: strictly increasing towards the wall, x = " << x;
            // Continuity: |dterm/dd| <= 1/sigma^2 * d <= 0.225 / 0.075^2 = 40 per m -> 0.04/mm.
            EXPECT_LT(t_on - prev_on, 0.05) << "on: no jump at x = " << x;
            EXPECT_GE(t_off, prev_off) << "off: non-decreasing";
        }
        // Off: the value is that of the cell centre, so constant across each cell.
        const double centre = (std::floor(x / kRes) + 0.5) * kRes;
        EXPECT_EQ(t_off, off.pointTerm(g, centre, y));
        on_values.insert(t_on);
        off_values.insert(t_off);
        prev_on = t_on;
        prev_off = t_off;
    }
    EXPECT_EQ(off_values.size(), 5u) << "one value per cell, 5 cells";
    EXPECT_EQ(on_values.size(), 225u) << "a new value at every millimetre";
}

TEST(LikelihoodFieldSubcell, ScanLikelihoodSeesSubCellShifts) {
    TiledGrid g(kRes);
    for (int cy = -40; cy < 40; ++cy) g.addLogOdds(20, cy, 2.0, 5.0);
    rbpf::filter::ScanPoints pts;
    for (int k = -2; k <= 2; ++k) {
        pts.x.push_back(1.025);
        pts.y.push_back(0.3 * k + 0.025);  // cell centres
    }
    const LikelihoodField on(params(true), kRes), off(params(false), kRes);
    const Pose2 truth{0.0, 0.0, 0.0}, shifted{-0.015, 0.0, 0.0};  // both in cells 20
    EXPECT_EQ(off.logLikelihood(g, pts, truth), off.logLikelihood(g, pts, shifted));
    EXPECT_GT(on.logLikelihood(g, pts, truth), on.logLikelihood(g, pts, shifted) + 1e-3);
    EXPECT_NEAR(on.logLikelihood(g, pts, shifted), 5 * thrunTerm(params(true), 0.015), 1e-5);
}

TEST(LikelihoodFieldSubcell, MatchesBruteForceOnARandomMap) {
    TiledGrid g(kRes);
    std::mt19937 rng(7);
    std::uniform_int_distribution<int> cell(-30, 29);
    for (int k = 0; k < 60; ++k) g.addLogOdds(cell(rng), cell(rng), 2.0, 5.0);
    for (int k = 0; k < 40; ++k) g.addLogOdds(cell(rng), cell(rng), -2.0, 5.0);  // free cells
    std::uniform_real_distribution<double> coord(-1.7, 1.7);
    for (double sigma : {0.075, 0.001}) {  // 0.001: too fine for the table, exact terms
        LikelihoodParams p = params(true);
        p.std_hit = sigma;
        const LikelihoodField lf(p, kRes);
        int near = 0;
        for (int k = 0; k < 3000; ++k) {
            const double x = coord(rng), y = coord(rng);
            const double d = nearestObstacle(g, x, y);
            near += d < p.max_corr_dist;
            EXPECT_NEAR(lf.pointTerm(g, x, y), thrunTerm(p, d), 1e-6)
                << "sigma " << sigma << " at (" << x << ", " << y << "), d = " << d;
        }
        EXPECT_GT(near, 1000) << "most points have an obstacle within range";
    }
}

TEST(LikelihoodFieldSubcell, DeclaredAsFilterParameterDefaultOff) {
    const auto specs = rbpf::filter::rbpfCommonParams();
    rbpf::ParamSet ps(specs);
    EXPECT_FALSE(rbpf::filter::fromParamSet(ps).likelihood.subcell);
    ps.setFromText("lf_subcell", "true", "filter.params.lf_subcell");
    EXPECT_TRUE(rbpf::filter::fromParamSet(ps).likelihood.subcell);
}
