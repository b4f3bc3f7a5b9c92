#include <rbpf/filter/LikelihoodField.h>
#include <rbpf/filter/Random.h>
#include <rbpf/map/TiledGrid.h>

#include "LikelihoodByHand.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>

using rbpf::Pose2;
using rbpf::filter::LikelihoodField;
using rbpf::filter::LikelihoodParams;
using rbpf::map::TiledGrid;
using rbpf::test::thrunTerm;

namespace {

constexpr double kRes = 0.05;

// A wall of occupied cells along cx = 20 (x in [1.00, 1.05) m), cy in [-40, 40).
TiledGrid wallMap() {
    TiledGrid g(kRes);
    for (int cy = -40; cy < 40; ++cy) g.addLogOdds(20, cy, 2.0, 5.0);
    return g;
}

}  // namespace

TEST(LikelihoodField, PointTermsMatchTheFormulaNearAWall) {
    LikelihoodParams p;
    p.std_hit = 0.1;
    p.max_corr_dist = 0.3;
    const LikelihoodField lf(p, kRes);
    const TiledGrid g = wallMap();
    // Points in cells cx = 20 (on the wall), 18 (2 cells off), 14 (6 cells = 0.3 m), 10 (far).
    EXPECT_NEAR(lf.pointTerm(g, 1.02, 0.0), thrunTerm(p, 0.0), 1e-12);
    EXPECT_NEAR(lf.pointTerm(g, 0.92, 0.0), thrunTerm(p, 0.10), 1e-12);
    EXPECT_NEAR(lf.pointTerm(g, 0.72, 0.0), thrunTerm(p, 0.30), 1e-12);
    EXPECT_NEAR(lf.pointTerm(g, 0.52, 0.0), thrunTerm(p, 0.30), 1e-12) << "beyond: the miss value";
    EXPECT_NEAR(lf.pointTerm(g, 1.13, 0.0), thrunTerm(p, 0.10), 1e-12) << "other side";
    // Near the end of the wall (cy = 39) the nearest cell is diagonal: sqrt(2^2 + 1^2) cells.
    EXPECT_NEAR(lf.pointTerm(g, 0.92, 40 * kRes + 0.01), thrunTerm(p, std::sqrt(5.0) * kRes),
                1e-12);
    // Unknown space far from anything.
    EXPECT_NEAR(lf.pointTerm(g, -50.0, 30.0), thrunTerm(p, 0.30), 1e-12);
}

TEST(LikelihoodField, ScanLogLikelihoodIsTemperedSumAndPeaksAtTruePose) {
    LikelihoodParams p;
    p.std_hit = 0.1;
    p.decimation = 2;
    p.lambda = 0.5;
    const LikelihoodField lf(p, kRes);
    const TiledGrid g = wallMap();
    // A 5-beam scan from the origin towards the wall: beams at -0.2 .. 0.2 rad.
    rbpf::io::Scan scan;
    scan.angle_min = -0.2f;
    scan.angle_increment = 0.1f;
    scan.max_range = 10.0f;
    for (int k = 0; k < 5; ++k) {
        const double a = -0.2 + 0.1 * k;
        scan.ranges.push_back(static_cast<float>(1.025 / std::cos(a)));
        scan.valid.push_back(1);
    }
    scan.valid[1] = 0;  // valid beams: 0, 2, 3, 4 -> decimated: 0, 3
    const auto pts = lf.prepare(scan, 0.0);
    ASSERT_EQ(pts.size(), 2u);
    EXPECT_NEAR(pts.x[0], 1.025, 1e-5);
    EXPECT_NEAR(pts.y[1], 1.025 * std::tan(0.1), 1e-5);

    const double at_truth = lf.logLikelihood(g, pts, {0.0, 0.0, 0.0});
    EXPECT_NEAR(at_truth, 0.5 * 2 * thrunTerm(p, 0.0), 1e-9);
    const double shifted = lf.logLikelihood(g, pts, {-0.1, 0.0, 0.0});
    EXPECT_NEAR(shifted, 0.5 * 2 * thrunTerm(p, 0.10), 1e-9);
    EXPECT_GT(at_truth, shifted);
    EXPECT_EQ(lf.prepare(scan, 1.0).size(), 0u) << "max_range drops longer beams";
}

// The search reads rows of occupied bits (TiledGrid::Tile::occupied); it must find what testing
// every cell of the disc finds: the same term, bit for bit, for points anywhere on sparse and
// dense maps, across tile borders and negative coordinates, for radii up to the window's and
// beyond it (the cell-by-cell search).
TEST(LikelihoodField, RowSearchFindsTheNearestOccupiedCellOfTheDisc) {
    rbpf::filter::Random rng(11);
    for (const double radius : {0.05, 0.12, 0.3, 0.5, 0.74, 0.76, 1.0}) {
        LikelihoodParams p;
        p.max_corr_dist = radius;
        const LikelihoodField lf(p, kRes);
        for (const double density : {0.002, 0.03, 0.3}) {
            TiledGrid g(kRes);
            for (int cy = -90; cy < 90; ++cy)
                for (int cx = -90; cx < 90; ++cx)
                    g.addLogOdds(cx, cy, rng.uniform() < density ? 1.0 : -1.0, 3.5);
            for (int n = 0; n < 3000; ++n) {
                const double wx = rng.uniform(-5.0, 5.0), wy = rng.uniform(-5.0, 5.0);
                const int cx = g.cellX(wx), cy = g.cellY(wy);
                const int k = static_cast<int>(std::ceil(radius / kRes)) + 1;
                double nearest = radius;  // the miss value's distance
                for (int dy = -k; dy <= k; ++dy)
                    for (int dx = -k; dx <= k; ++dx) {
                        const double d = std::sqrt(static_cast<double>(dx * dx + dy * dy)) * kRes;
                        if (d <= radius + 1e-9 && g.occupied(cx + dx, cy + dy))
                            nearest = std::min(nearest, d);
                    }
                ASSERT_EQ(lf.pointTerm(g, wx, wy), lf.termAtDistance(nearest))
                    << "radius " << radius << ", density " << density << ", point " << wx << ", "
                    << wy;
            }
        }
    }
}

namespace {

// The term of point k placed with `pose` (c, s: its cosine and sine), by pointTerm, which keeps
// nothing between calls: the point turned and moved as every form places it, x + c px - s py and
// y + s px + c py.
double placedTerm(const LikelihoodField& lf, const TiledGrid& g,
                  const rbpf::filter::ScanPoints& pts, std::size_t k, const Pose2& pose, double c,
                  double s) {
    return lf.pointTerm(g, pose.x + c * pts.x[k] - s * pts.y[k],
                        pose.y + s * pts.x[k] + c * pts.y[k]);
}

// lambda * the sum of the point terms in their order: what logLikelihood must return.
double sumOfTerms(const LikelihoodField& lf, const TiledGrid& g,
                  const rbpf::filter::ScanPoints& pts, const Pose2& pose) {
    const double c = std::cos(pose.theta), s = std::sin(pose.theta);
    double sum = 0.0;
    for (std::size_t k = 0; k < pts.size(); ++k) sum += placedTerm(lf, g, pts, k, pose, c, s);
    return lf.params().lambda * sum;
}

}  // namespace

// logLikelihood keeps the distances it found for the cells of the grid it last read: they must
// be forgotten when that grid is written, and not be taken for another grid or another field.
TEST(LikelihoodField, LogLikelihoodIsTheSumOfItsTermsAfterWritesCopiesAndOtherFields) {
    LikelihoodParams narrow, wide;
    narrow.max_corr_dist = 0.15;
    wide.max_corr_dist = 0.4;
    wide.lambda = 0.7;
    const LikelihoodField a_field(narrow, kRes), b_field(wide, kRes);
    rbpf::filter::Random rng(5);
    rbpf::filter::ScanPoints pts;
    for (int k = 0; k < 200; ++k) {
        pts.x.push_back(rng.uniform(-3.0, 3.0));
        pts.y.push_back(rng.uniform(-3.0, 3.0));
    }
    TiledGrid a(kRes);
    // Each check evaluates one field on `a` at poses near the origin, twice each; a write
    // between two checks of one field must not leave the first check's distances in use.
    const auto check = [&](const LikelihoodField& lf, const TiledGrid& g, const char* what) {
        for (int n = 0; n < 20; ++n) {
            const Pose2 pose{rng.uniform(-0.1, 0.1), rng.uniform(-0.1, 0.1),
                             rng.uniform(-0.2, 0.2)};
            for (int twice = 0; twice < 2; ++twice)
                ASSERT_EQ(lf.logLikelihood(g, pts, pose), sumOfTerms(lf, g, pts, pose)) << what;
        }
    };
    const auto scatter = [&](TiledGrid& g, double density) {
        for (int cy = -70; cy < 70; ++cy)
            for (int cx = -70; cx < 70; ++cx)
                if (rng.uniform() < density) g.addLogOdds(cx, cy, 1.0, 3.5);
    };
    check(a_field, a, "empty grid");
    scatter(a, 0.01);
    check(a_field, a, "after cells were added");
    check(b_field, a, "another field on the same grid");
    const TiledGrid copy = a;
    std::vector<float> ranges(90, 2.5f);
    std::vector<unsigned char> valid(90, 1);
    a.insertScan({0.3, -0.2, 0.4}, {}, ranges, valid, -1.5, 3.0 / 90, 30.0, 30.0, {});
    check(b_field, a, "after a scan was inserted");
    // The copy still holds the cells from before the scan; each grid's terms are its own.
    for (int n = 0; n < 20; ++n) {
        const Pose2 pose{rng.uniform(-0.1, 0.1), rng.uniform(-0.1, 0.1), rng.uniform(-0.2, 0.2)};
        ASSERT_EQ(b_field.logLikelihood(copy, pts, pose), sumOfTerms(b_field, copy, pts, pose));
        ASSERT_EQ(b_field.logLikelihood(a, pts, pose), sumOfTerms(b_field, a, pts, pose));
        ASSERT_NE(sumOfTerms(b_field, copy, pts, pose), sumOfTerms(b_field, a, pts, pose))
            << "the scan must have changed what the points see";
    }
    check(a_field, copy, "the copy, with the first field again");
    // A grid moved from is left empty: its terms are the empty grid's, not the cells it had.
    TiledGrid moved_to = std::move(a);
    check(b_field, moved_to, "the grid moved to");
    check(b_field, a, "the grid moved from");
    EXPECT_EQ(a.tileCount(), 0u);
    EXPECT_EQ(b_field.logLikelihood(a, pts, {}), b_field.logLikelihood(TiledGrid(kRes), pts, {}));
    a.addLogOdds(3, 4, 1.0, 3.5);  // and it can be written again
    check(b_field, a, "the grid moved from, written");
}

TEST(TiledGrid, FloorToIntIsTheFloor) {
    rbpf::filter::Random rng(3);
    std::vector<double> values = {0.0,          -0.0,         1e-300,       -1e-300, 0.5,
                                  -0.5,         1.0,          -1.0,         -2.0,    2.999999999,
                                  -2.000000001, 2147483646.5, -2147483647.5};
    for (int n = 0; n < 100000; ++n) values.push_back(rng.uniform(-1e6, 1e6));
    for (int n = 0; n < 1000; ++n) values.push_back(static_cast<double>(n - 500) * 0.05 / 0.05);
    for (const double v : values)
        ASSERT_EQ(TiledGrid::floorToInt(v), static_cast<int>(std::floor(v))) << v;
}

namespace {

// Two grids of scattered occupied cells and a scan of 60 points, drawn from `rng`, and a field
// with lambda 0.6: what the tests of the lattice and the climb's steps evaluate.
struct MapsAndScan {
    TiledGrid g{kRes}, other{kRes};
    rbpf::filter::ScanPoints pts;
    LikelihoodParams params;
    explicit MapsAndScan(rbpf::filter::Random& rng) {
        for (int cy = -80; cy < 80; ++cy)
            for (int cx = -80; cx < 80; ++cx) {
                if (rng.uniform() < 0.04) g.addLogOdds(cx, cy, 1.0, 3.5);
                if (rng.uniform() < 0.04) other.addLogOdds(cx, cy, 1.0, 3.5);
            }
        params.lambda = 0.6;
        for (int k = 0; k < 60; ++k) {
            const double a = rng.uniform(-1.5, 1.5), r = rng.uniform(0.3, 3.0);
            pts.x.push_back(r * std::cos(a));
            pts.y.push_back(r * std::sin(a));
        }
    }
};

}  // namespace

// The lattice form must give, pose for pose, the very number the single-pose form gives: on
// lattices whose poses lie a fraction of a cell apart (the proposal's grid, where most of the
// points' cells repeat), a cell or more apart, with repeated or unordered coordinates, and
// after the memo was last filled from another grid.
TEST(LikelihoodField, EveryPoseOfALatticeHasTheLogLikelihoodOfThatPoseAlone) {
    rbpf::filter::Random rng(17);
    const MapsAndScan m(rng);
    const TiledGrid &g = m.g, &other = m.other;
    const rbpf::filter::ScanPoints& pts = m.pts;
    const LikelihoodField lf(m.params, kRes);
    const auto axis = [&](double centre, double step, int n) {
        std::vector<double> v;
        for (int i = 0; i < n; ++i) v.push_back(centre - step * (n / 2) + step * i);
        return v;
    };
    std::vector<rbpf::filter::PoseLattice> lattices;
    for (const double step : {0.0125, 0.025, 0.05, 0.11})
        lattices.push_back({axis(rng.uniform(-0.5, 0.5), step, 5),
                            axis(rng.uniform(-0.5, 0.5), step, 5), axis(0.3, 0.025, 5)});
    lattices.push_back({{0.1, 0.1, -0.3, 0.1}, {0.2}, {0.0, 3.1, 0.0}});  // repeats, unordered
    lattices.push_back({{0.01}, {0.02}, {0.03}});
    lattices.push_back({{}, {0.0}, {0.0}});  // no poses
    std::vector<double> out;
    for (const auto& lattice : lattices) {
        lf.logLikelihood(other, pts, Pose2{});  // the memo holds the other grid's cells
        lf.logLikelihood(g, pts, lattice, out);
        const std::vector<Pose2> poses = lattice.poses();
        ASSERT_EQ(out.size(), lattice.size());
        ASSERT_EQ(poses.size(), lattice.size());
        for (std::size_t n = 0; n < poses.size(); ++n) {
            ASSERT_EQ(out[n], lf.logLikelihood(g, pts, poses[n])) << "pose " << n;
            ASSERT_EQ(out[n], sumOfTerms(lf, g, pts, poses[n])) << "pose " << n;
        }
    }
    // The poses are the lattice's in its order: x slowest, heading fastest.
    const rbpf::filter::PoseLattice small{{1, 2}, {3, 4, 5}, {6, 7}};
    const std::vector<Pose2> poses = small.poses();
    ASSERT_EQ(poses.size(), 12u);
    EXPECT_EQ(poses[(1 * 3 + 2) * 2 + 1].x, 2);
    EXPECT_EQ(poses[(1 * 3 + 2) * 2 + 1].y, 5);
    EXPECT_EQ(poses[(1 * 3 + 2) * 2 + 1].theta, 7);
    EXPECT_EQ(poses[1].theta, 7);
    EXPECT_EQ(poses[2].y, 4);
    // Empty points: every pose's sum is 0.
    lf.logLikelihood(g, rbpf::filter::ScanPoints{}, small, out);
    EXPECT_EQ(out, std::vector<double>(12, 0.0));
}

// The hill climb's four translations, evaluated together, must give the very numbers the
// single-pose form gives at those poses: for steps of a cell or more, a fraction of a cell (where
// most points keep their cell) and 0, at a pose on the axes, and after the memo was last filled
// from another grid.
TEST(LikelihoodField, EachStepOfTheClimbHasTheLogLikelihoodOfThatPoseAlone) {
    rbpf::filter::Random rng(23);
    const MapsAndScan m(rng);
    const TiledGrid &g = m.g, &other = m.other;
    const rbpf::filter::ScanPoints& pts = m.pts;
    const LikelihoodField lf(m.params, kRes);
    std::vector<Pose2> centres = {{0.0, 0.0, 0.0}, {-0.0, 0.0, -0.0}};
    for (int n = 0; n < 20; ++n)
        centres.push_back({rng.uniform(-0.5, 0.5), rng.uniform(-0.5, 0.5), rng.uniform(-3, 3)});
    std::array<double, 4> out{};
    for (const Pose2& c : centres)
        for (const double step : {0.1, 0.05, 0.025, 0.0125, 0.05 / 32, 0.0}) {
            lf.logLikelihood(other, pts, Pose2{});  // the memo holds the other grid's cells
            lf.logLikelihoodOfSteps(g, pts, c, step, out);
            const Pose2 moves[4] = {{c.x + step, c.y, c.theta},
                                    {c.x - step, c.y, c.theta},
                                    {c.x, c.y + step, c.theta},
                                    {c.x, c.y - step, c.theta}};
            for (int i = 0; i < 4; ++i) {
                ASSERT_EQ(out[i], lf.logLikelihood(g, pts, moves[i])) << "move " << i;
                ASSERT_EQ(out[i], sumOfTerms(lf, g, pts, moves[i])) << "move " << i;
            }
        }
    // No points: every sum is 0.
    lf.logLikelihoodOfSteps(g, rbpf::filter::ScanPoints{}, centres[2], 0.05, out);
    EXPECT_EQ(out, (std::array<double, 4>{0.0, 0.0, 0.0, 0.0}));
}

TEST(LikelihoodField, PointTermsAreTheTermsOfTheSumInTheirOrder) {
    rbpf::filter::Random rng(29);
    TiledGrid g(kRes);
    for (int cy = -60; cy < 60; ++cy)
        for (int cx = -60; cx < 60; ++cx)
            if (rng.uniform() < 0.05) g.addLogOdds(cx, cy, 1.0, 3.5);
    const LikelihoodField lf(LikelihoodParams{}, kRes);
    rbpf::filter::ScanPoints pts;
    for (int k = 0; k < 80; ++k) {
        pts.x.push_back(rng.uniform(-2.5, 2.5));
        pts.y.push_back(rng.uniform(-2.5, 2.5));
    }
    std::vector<double> terms = {1.0, 2.0};
    for (int n = 0; n < 10; ++n) {
        const Pose2 pose{rng.uniform(-0.2, 0.2), rng.uniform(-0.2, 0.2), rng.uniform(-1, 1)};
        lf.pointTerms(g, pts, pose, terms);
        ASSERT_EQ(terms.size(), pts.size());
        const double c = std::cos(pose.theta), s = std::sin(pose.theta);
        for (std::size_t k = 0; k < pts.size(); ++k)
            ASSERT_EQ(terms[k], placedTerm(lf, g, pts, k, pose, c, s)) << "point " << k;
    }
    lf.pointTerms(g, rbpf::filter::ScanPoints{}, Pose2{}, terms);
    EXPECT_TRUE(terms.empty());
}
