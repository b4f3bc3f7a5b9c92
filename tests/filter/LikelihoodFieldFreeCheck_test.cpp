// The free-cell test of the likelihood field (LikelihoodParams::free_check, lf_free_check).
#include <rbpf/core/Params.h>
#include <rbpf/filter/LikelihoodField.h>
#include <rbpf/filter/RbpfParams.h>
#include <rbpf/io/Scan.h>
#include <rbpf/map/TiledGrid.h>

#include <gtest/gtest.h>

#include <cmath>

using rbpf::Pose2;
using rbpf::filter::LikelihoodField;
using rbpf::filter::LikelihoodParams;
using rbpf::filter::ScanPoints;
using rbpf::map::TiledGrid;

namespace {

constexpr double kRes = 0.05;

LikelihoodParams params(bool free_check, bool hit_means = false) {
    LikelihoodParams p;
    p.std_hit = 0.075;
    p.max_corr_dist = 0.3;
    p.decimation = 1;
    p.free_check = free_check;
    p.hit_means = hit_means;
    return p;
}

// A wall three cells thick (x cells 20..22, y cells -10..9), x from 1.00 to 1.15 m.
TiledGrid thickWall() {
    TiledGrid g(kRes);
    for (int cy = -10; cy < 10; ++cy)
        for (int cx = 20; cx <= 22; ++cx) g.addLogOdds(cx, cy, 2.0, 5.0);
    return g;
}

// One beam from the origin along +x ending at `range`, as LikelihoodField::prepare makes it.
ScanPoints beam(const LikelihoodField& lf, double range) {
    rbpf::io::Scan scan;
    scan.sensor_pose = {0.0, 0.025, 0.0};  // along the cell centres of row 0
    scan.angle_min = 0.0;
    scan.angle_increment = 0.01;
    scan.max_range = 30.0f;
    scan.ranges = {static_cast<float>(range)};
    scan.valid = {1};
    return lf.prepare(scan, 0.0);
}

double term(const LikelihoodField& lf, const TiledGrid& g, const ScanPoints& pts) {
    return lf.pointTerm(g, pts, 0, Pose2{}, 1.0, 0.0);
}

}  // namespace

TEST(LikelihoodFieldFreeCheck, PreparedPointsCarryTheirFreeCompanion) {
    const LikelihoodField on(params(true), kRes), off(params(false), kRes);
    const ScanPoints p = beam(on, 2.0);
    ASSERT_EQ(p.size(), 1u);
    ASSERT_EQ(p.free_x.size(), 1u);
    EXPECT_NEAR(p.x[0] - p.free_x[0], std::sqrt(2.0) * kRes, 1e-9) << "sqrt(2) cells back";
    EXPECT_NEAR(p.free_y[0], 0.025, 1e-9);
    EXPECT_TRUE(beam(off, 2.0).free_x.empty());
}

TEST(LikelihoodFieldFreeCheck, EndpointsBehindAnObstacleDoNotMatchItsFarFace) {
    const TiledGrid g = thickWall();
    for (const bool means : {false, true}) {
        const LikelihoodField on(params(true, means), kRes), off(params(false, means), kRes);
        // In front of the wall (x = 0.975, cell 19): the near face, 1 cell, either way.
        const ScanPoints front = beam(on, 0.975);
        EXPECT_NEAR(term(on, g, front), on.termAtDistance(0.05), 1e-6) << "means " << means;
        EXPECT_NEAR(term(off, g, front), off.termAtDistance(0.05), 1e-6);
        // Behind it (x = 1.175, cell 23): without the test the far face one cell away; with
        // it, that face and the middle are refused (the beam would have crossed occupied
        // cells just before them), so the near face, 3 cells away, is what counts.
        const ScanPoints behind = beam(on, 1.175);
        EXPECT_NEAR(term(off, g, behind), off.termAtDistance(0.05), 1e-6) << "means " << means;
        EXPECT_NEAR(term(on, g, behind), on.termAtDistance(0.15), 1e-5) << "means " << means;
        // The scan likelihood uses the same test (ranges are floats: 1e-5).
        EXPECT_NEAR(on.logLikelihood(g, behind, Pose2{}), on.termAtDistance(0.15), 1e-5);
    }
}

TEST(LikelihoodFieldFreeCheck, DeclaredAsFilterParameterDefaultOff) {
    rbpf::ParamSet ps(rbpf::filter::rbpfCommonParams());
    EXPECT_FALSE(rbpf::filter::fromParamSet(ps).likelihood.free_check);
    ps.setFromText("lf_free_check", "true", "filter.params.lf_free_check");
    EXPECT_TRUE(rbpf::filter::fromParamSet(ps).likelihood.free_check);
}
