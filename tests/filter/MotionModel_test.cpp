#include <rbpf/filter/MotionModel.h>
#include <rbpf/filter/Random.h>

#include <gtest/gtest.h>

#include <cmath>

using rbpf::Pose2;
using rbpf::filter::MotionModel;
using rbpf::filter::MotionParams;
using rbpf::filter::Random;

namespace {

struct Moments {
    double mass = 0, mx = 0, my = 0, mt = 0, cxx = 0, cyy = 0, ctt = 0, cxy = 0;
};

// Riemann sum of the density over a box of +-6 sigma around the mean, in world coordinates.
Moments integrate(const MotionModel& m, const Pose2& prev, const Pose2& u) {
    const Pose2 mean = prev.oplus(u);
    const auto s = m.sigmas(u);
    const double rx = 6 * (s.x + s.y), rt = 6 * s.theta;  // world x/y mix the robot axes
    const int n = 60, nt = 40;
    const double hx = 2 * rx / n, ht = 2 * rt / nt;
    Moments r;
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j)
            for (int k = 0; k < nt; ++k) {
                const Pose2 x{mean.x - rx + (i + 0.5) * hx, mean.y - rx + (j + 0.5) * hx,
                              rbpf::wrapAngle(mean.theta - rt + (k + 0.5) * ht)};
                const double p = std::exp(m.logDensity(x, prev, u)) * hx * hx * ht;
                const double dx = x.x - mean.x, dy = x.y - mean.y;
                const double dt = rbpf::wrapAngle(x.theta - mean.theta);
                r.mass += p;
                r.mx += p * dx;
                r.my += p * dy;
                r.mt += p * dt;
                r.cxx += p * dx * dx;
                r.cyy += p * dy * dy;
                r.ctt += p * dt * dt;
                r.cxy += p * dx * dy;
            }
    return r;
}

}  // namespace

TEST(MotionModel, SigmasFollowGmappingFormWithFloors) {
    const MotionModel m(MotionParams{});
    const auto s0 = m.sigmas({0, 0, 0});
    EXPECT_DOUBLE_EQ(s0.x, 0.01);
    EXPECT_DOUBLE_EQ(s0.theta, 0.005);
    const auto s = m.sigmas({1.0, 0.0, 0.5});
    EXPECT_NEAR(s.x, 0.1 * 1.0 + 0.1 * 0.5 + 0.01, 1e-12);
    EXPECT_NEAR(s.y, 0.1 * 0.5 + 0.03 * 1.0 + 0.01, 1e-12);
    EXPECT_NEAR(s.theta, 0.2 * 0.5 + 0.2 * 1.0 + 0.005, 1e-12);
}

TEST(MotionModel, DensityIntegratesToOne) {
    const MotionModel m(MotionParams{});
    for (const Pose2& u : {Pose2{0.3, 0.02, 0.1}, Pose2{0.0, 0.0, 0.0}, Pose2{-0.2, 0.1, -0.4}}) {
        const Moments r = integrate(m, {1.0, -2.0, 2.5}, u);
        EXPECT_NEAR(r.mass, 1.0, 0.01) << "u=(" << u.x << "," << u.y << "," << u.theta << ")";
    }
}

TEST(MotionModel, SamplerMomentsMatchDensity) {
    const MotionModel m(MotionParams{});
    const Pose2 prev{1.0, -2.0, 2.5}, u{0.4, 0.05, 0.3};
    const Moments d = integrate(m, prev, u);
    const Pose2 mean = prev.oplus(u);
    Random rng(42);
    const int n = 200000;
    Moments s;
    for (int i = 0; i < n; ++i) {
        const Pose2 x = m.sample(prev, u, rng);
        const double dx = x.x - mean.x, dy = x.y - mean.y;
        const double dt = rbpf::wrapAngle(x.theta - mean.theta);
        s.mx += dx / n;
        s.my += dy / n;
        s.mt += dt / n;
        s.cxx += dx * dx / n;
        s.cyy += dy * dy / n;
        s.ctt += dt * dt / n;
        s.cxy += dx * dy / n;
    }
    // Sample means: within ~4 standard errors; second moments within 3 %.
    EXPECT_NEAR(s.mx, d.mx / d.mass, 4 * std::sqrt(d.cxx / n));
    EXPECT_NEAR(s.my, d.my / d.mass, 4 * std::sqrt(d.cyy / n));
    EXPECT_NEAR(s.mt, d.mt / d.mass, 4 * std::sqrt(d.ctt / n));
    EXPECT_NEAR(s.cxx / (d.cxx / d.mass), 1.0, 0.03);
    EXPECT_NEAR(s.cyy / (d.cyy / d.mass), 1.0, 0.03);
    EXPECT_NEAR(s.ctt / (d.ctt / d.mass), 1.0, 0.03);
    EXPECT_NEAR(s.cxy, d.cxy / d.mass, 0.05 * std::sqrt(d.cxx * d.cyy) / d.mass);
}

TEST(MotionModel, DensityPeaksAtOdometryPrediction) {
    const MotionModel m(MotionParams{});
    const Pose2 prev{0.5, 0.5, -3.0}, u{0.5, 0.0, 0.2};
    const Pose2 mean = prev.oplus(u);
    const double at_mean = m.logDensity(mean, prev, u);
    EXPECT_GT(at_mean, m.logDensity({mean.x + 0.02, mean.y, mean.theta}, prev, u));
    EXPECT_GT(at_mean, m.logDensity({mean.x, mean.y, mean.theta + 0.02}, prev, u));
    // Angles across the +-pi seam are wrapped.
    const Pose2 seam_prev{0, 0, 3.1}, seam_u{0, 0, 0.1};
    EXPECT_NEAR(m.logDensity(seam_prev.oplus(seam_u), seam_prev, seam_u),
                m.logDensity(Pose2{0, 0, 0.1}, Pose2{}, seam_u), 1e-9);
}

TEST(MotionModel, OneDensityGivesE1sValueAtEveryPose) {
    // A density made once for (prev, u) and read at many poses, around the prediction and
    // across the +-pi seam, against E1 written out for each pose.
    const MotionModel m(MotionParams{});
    const Pose2 prev{1.5, -0.5, 2.9}, u{0.4, 0.05, 0.3};
    const MotionModel::Density density = m.density(prev, u);
    const auto s = m.sigmas(u);
    const Pose2 mean = prev.oplus(u);
    int n = 0;
    for (int i = -3; i <= 3; ++i)
        for (int j = -3; j <= 3; ++j)
            for (int k = -3; k <= 3; ++k) {
                const Pose2 x{mean.x + 0.03 * i, mean.y + 0.04 * j,
                              rbpf::wrapAngle(mean.theta + 0.05 * k)};
                const double c = std::cos(prev.theta), sn = std::sin(prev.theta);
                const double dx = c * (x.x - prev.x) + sn * (x.y - prev.y);
                const double dy = -sn * (x.x - prev.x) + c * (x.y - prev.y);
                const double ex = (dx - u.x) / s.x, ey = (dy - u.y) / s.y;
                const double et = rbpf::wrapAngle(x.theta - prev.theta - u.theta) / s.theta;
                const double e1 = -0.5 * (ex * ex + ey * ey + et * et) -
                                  std::log(s.x * s.y * s.theta) - 1.5 * std::log(2.0 * M_PI);
                ASSERT_NEAR(density(x), e1, 1e-9 * std::max(1.0, std::abs(e1)))
                    << i << " " << j << " " << k;
                ASSERT_EQ(density(x), m.logDensity(x, prev, u));
                ++n;
            }
    EXPECT_EQ(n, 343);
}
