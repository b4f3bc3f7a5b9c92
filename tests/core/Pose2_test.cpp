#include <rbpf/core/Pose2.h>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

namespace {

using rbpf::Pose2;
using rbpf::wrapAngle;

TEST(Pose2, WrapAngleKeepsAnglesInRangeAndMovesOthersByWholeTurns) {
    std::mt19937_64 gen(7);
    std::uniform_real_distribution<double> in(-M_PI, M_PI);
    for (int i = 0; i < 100000; ++i) {
        const double a = in(gen);
        if (a == -M_PI) continue;
        ASSERT_EQ(wrapAngle(a), a) << "an angle in (-pi, pi] comes back unchanged";
    }
    EXPECT_EQ(wrapAngle(M_PI), M_PI);
    EXPECT_EQ(wrapAngle(-M_PI), M_PI) << "-pi is the same direction as pi, and pi is in range";
    EXPECT_EQ(wrapAngle(0.0), 0.0);
    std::uniform_int_distribution<int> turns(-1000, 1000);
    for (int i = 0; i < 100000; ++i) {
        const double a = in(gen);
        const int k = turns(gen);
        const double w = wrapAngle(a + 2.0 * M_PI * k);
        ASSERT_GT(w, -M_PI);
        ASSERT_LE(w, M_PI);
        // The same direction: the difference is a whole number of turns, to rounding.
        const double d = (a + 2.0 * M_PI * k - w) / (2.0 * M_PI);
        ASSERT_NEAR(d, std::round(d), 1e-12) << a << " + " << k << " turns";
        ASSERT_NEAR(std::cos(w), std::cos(a), 1e-9);
        ASSERT_NEAR(std::sin(w), std::sin(a), 1e-9);
    }
    EXPECT_NEAR(wrapAngle(3.0 * M_PI), M_PI, 1e-12);
    EXPECT_NEAR(wrapAngle(-3.0 * M_PI), M_PI, 1e-12);
    EXPECT_NEAR(wrapAngle(1.5 * M_PI), -0.5 * M_PI, 1e-15);
    EXPECT_NEAR(wrapAngle(-1.5 * M_PI), 0.5 * M_PI, 1e-15);
    EXPECT_TRUE(std::isnan(wrapAngle(std::numeric_limits<double>::quiet_NaN())));
    EXPECT_TRUE(std::isnan(wrapAngle(std::numeric_limits<double>::infinity())));
    EXPECT_TRUE(std::isnan(wrapAngle(-std::numeric_limits<double>::infinity())));
}

TEST(Pose2, OplusAndOminusAreInverse) {
    std::mt19937_64 gen(11);
    std::uniform_real_distribution<double> xy(-50.0, 50.0), th(-10.0, 10.0);
    for (int i = 0; i < 10000; ++i) {
        const Pose2 a{xy(gen), xy(gen), th(gen)}, b{xy(gen), xy(gen), th(gen)};
        const Pose2 ab = a.oplus(b);
        ASSERT_GT(ab.theta, -M_PI);
        ASSERT_LE(ab.theta, M_PI);
        const Pose2 back = ab.ominus(a);
        ASSERT_NEAR(back.x, b.x, 1e-9);
        ASSERT_NEAR(back.y, b.y, 1e-9);
        ASSERT_NEAR(wrapAngle(back.theta - b.theta), 0.0, 1e-12);
        const Pose2 again = a.oplus(back);
        ASSERT_NEAR(again.x, ab.x, 1e-9);
        ASSERT_NEAR(again.y, ab.y, 1e-9);
    }
}

}  // namespace
