#include <rbpf/eval/MotionNoise.h>
#include <rbpf/filter/Random.h>

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

using rbpf::Pose2;
using rbpf::TimedPose;
using rbpf::eval::fitMotionNoise;
using rbpf::filter::MotionModel;
using rbpf::filter::MotionParams;

namespace {

/// Poses integrated from `increments`, starting at the origin, stamped 0, 1, 2, ...
std::vector<TimedPose> integrate(const std::vector<Pose2>& increments) {
    std::vector<TimedPose> v{{0.0, Pose2{}}};
    for (const Pose2& u : increments) v.push_back({v.back().t + 1.0, v.back().pose.oplus(u)});
    return v;
}

std::vector<Pose2> repeated(const Pose2& u, int n) { return std::vector<Pose2>(n, u); }

}  // namespace

TEST(MotionNoise, RecoversHowWideTheErrorIsOnEachAxis) {
    // Every pose an update (thresholds 0). The true increment is u plus E1's noise scaled by
    // 0.5 in x, 1 in y and 0.25 in theta; the fit must give those scales back. Over 3000
    // increments an RMS has a relative standard deviation of 1/sqrt(6000) = 1.3 %, so 5 % is
    // about four of them.
    const MotionParams params;
    const MotionModel model(params);
    rbpf::filter::Random rng(7);
    std::vector<Pose2> u, d;
    for (int k = 0; k < 3000; ++k) {
        const Pose2 uk{0.3 + 0.2 * std::sin(k / 7.0), 0.02 * std::cos(k / 5.0),
                       0.3 * std::sin(k / 11.0)};
        const MotionModel::Sigmas s = model.sigmas(uk);
        u.push_back(uk);
        d.push_back({uk.x + 0.5 * s.x * rng.normal(), uk.y + 1.0 * s.y * rng.normal(),
                     uk.theta + 0.25 * s.theta * rng.normal()});
    }
    const auto fit = fitMotionNoise(integrate(u), integrate(d), params, 0.0, 0.0);
    EXPECT_EQ(fit.increments, 3000u);
    EXPECT_EQ(fit.unmatched, 0u);
    EXPECT_NEAR(fit.x, 0.5, 0.025);
    EXPECT_NEAR(fit.y, 1.0, 0.05);
    EXPECT_NEAR(fit.theta, 0.25, 0.0125);
    const double all = std::sqrt((0.25 + 1.0 + 0.0625) / 3.0);
    EXPECT_NEAR(fit.all, all, 0.05 * all);
    // The same error scored against a model twice as wide reads half as wide.
    MotionParams wide = params;
    wide.srr *= 2.0;
    wide.srt *= 2.0;
    wide.str *= 2.0;
    wide.stt *= 2.0;
    wide.sigma0 *= 2.0;
    wide.sigma0_theta *= 2.0;
    const auto half = fitMotionNoise(integrate(u), integrate(d), wide, 0.0, 0.0);
    EXPECT_NEAR(half.x, 0.5 * fit.x, 1e-9);
    EXPECT_NEAR(half.theta, 0.5 * fit.theta, 1e-9);
}

TEST(MotionNoise, ScoresTheIncrementsTheFilterWouldSee) {
    const MotionParams params;
    // 100 steps of 0.25 m: an update every 4 steps at linear_update 0.9 m (3 steps are 0.75 m),
    // 25 in all; exact odometry has no error. (Thresholds between step multiples, so rounding
    // in the sums cannot move an update.)
    const auto line = integrate(repeated({0.25, 0.0, 0.0}, 100));
    auto fit = fitMotionNoise(line, line, params, 0.9, 0.45);
    EXPECT_EQ(fit.increments, 25u);
    EXPECT_EQ(fit.all, 0.0);
    // Turning on the spot, 0.125 rad a step: an update every 4 steps at angular_update 0.45 rad.
    const auto spin = integrate(repeated({0.0, 0.0, 0.125}, 40));
    fit = fitMotionNoise(spin, spin, params, 0.9, 0.45);
    EXPECT_EQ(fit.increments, 10u);
    // Each increment of 1 m whose reference went 1.1 m: e.x = 0.1 against sigma_x = 0.1 * 1 +
    // 0.01, so the x ratio is 0.1 / 0.11 and y, theta are 0.
    const auto longer = integrate(repeated({0.275, 0.0, 0.0}, 100));
    fit = fitMotionNoise(line, longer, params, 0.9, 0.45);
    EXPECT_EQ(fit.increments, 25u);
    EXPECT_NEAR(fit.x, 0.1 / 0.11, 1e-9);
    EXPECT_NEAR(fit.y, 0.0, 1e-9);
    EXPECT_NEAR(fit.theta, 0.0, 1e-9);
    EXPECT_NEAR(fit.all, 0.1 / 0.11 / std::sqrt(3.0), 1e-9);
}

TEST(MotionNoise, SkipsOdometryPosesTheReferenceLacks) {
    const MotionParams params;
    const auto odometry = integrate(repeated({0.25, 0.0, 0.0}, 100));
    std::vector<TimedPose> reference;
    for (const auto& p : odometry)
        if (static_cast<int>(p.t) % 10 != 3) reference.push_back(p);  // 10 poses missing
    const auto fit = fitMotionNoise(odometry, reference, params, 1.0, 0.5);
    EXPECT_EQ(fit.unmatched, 10u);
    EXPECT_GT(fit.increments, 20u);
    EXPECT_EQ(fit.all, 0.0);
}

TEST(MotionNoise, NoIncrementGivesNaN) {
    const MotionParams params;
    const auto still = integrate(repeated({0.01, 0.0, 0.0}, 5));  // 5 cm in all
    const auto fit = fitMotionNoise(still, still, params, 1.0, 0.5);
    EXPECT_EQ(fit.increments, 0u);
    EXPECT_TRUE(std::isnan(fit.all));
    EXPECT_TRUE(std::isnan(fit.x));
    // Nothing paired: the reference's times are elsewhere.
    std::vector<TimedPose> elsewhere = integrate(repeated({0.5, 0.0, 0.0}, 10));
    for (auto& p : elsewhere) p.t += 1000.0;
    const auto none =
        fitMotionNoise(integrate(repeated({0.5, 0.0, 0.0}, 10)), elsewhere, params, 1.0, 0.5);
    EXPECT_EQ(none.increments, 0u);
    EXPECT_EQ(none.unmatched, 11u);
}
