#include <rbpf/filter/Random.h>

#include <gtest/gtest.h>

#include <cmath>

using rbpf::filter::Random;

TEST(Random, SameSeedSameSequenceBitForBit) {
    Random a(7), b(7), c(8);
    bool differs = false;
    for (int i = 0; i < 1000; ++i) {
        const double x = a.normal(), y = b.normal(), z = c.normal();
        EXPECT_EQ(x, y);
        differs = differs || x != z;
    }
    EXPECT_TRUE(differs);
}

TEST(Random, StreamsAreReproducibleAndDistinct) {
    Random s1 = Random::stream(1, 10, 3), s2 = Random::stream(1, 10, 3);
    Random s3 = Random::stream(1, 10, 4), s4 = Random::stream(1, 11, 3);
    const auto v1 = s1.next();
    EXPECT_EQ(v1, s2.next());
    EXPECT_NE(v1, s3.next());
    EXPECT_NE(v1, s4.next());
}

TEST(Random, UniformAndNormalMoments) {
    Random r(123);
    const int n = 200000;
    double su = 0, su2 = 0, sn = 0, sn2 = 0;
    for (int i = 0; i < n; ++i) {
        const double u = r.uniform();
        ASSERT_GE(u, 0.0);
        ASSERT_LT(u, 1.0);
        su += u;
        su2 += u * u;
        const double g = r.normal();
        sn += g;
        sn2 += g * g;
    }
    EXPECT_NEAR(su / n, 0.5, 0.005);
    EXPECT_NEAR(su2 / n - 0.25, 1.0 / 12.0, 0.002);
    EXPECT_NEAR(sn / n, 0.0, 0.01);
    EXPECT_NEAR(sn2 / n, 1.0, 0.01);
    for (int i = 0; i < 1000; ++i) EXPECT_LT(r.below(7), 7u);
}
