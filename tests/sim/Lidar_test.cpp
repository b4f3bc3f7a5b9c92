#include <rbpf/sim/Lidar.h>

#include <gtest/gtest.h>

#include <cmath>

namespace rbpf::sim {
namespace {

/// 5 m x 5 m, res 0.05, a wall whose face is at x = 3.0 (cells 60..61), nothing else.
World wallWorld() {
    World w(100, 100, 0.05);
    for (int cy = 0; cy < w.height; ++cy)
        for (int cx = 60; cx <= 61; ++cx) w.set(cx, cy, true);
    return w;
}

TEST(Lidar, BeamTowardWallAtKnownDistanceIsExact) {
    const World w = wallWorld();
    EXPECT_NEAR(castRay(w, 1.0, 2.5, 0.0, 30.0), 2.0, 1e-12);
    EXPECT_NEAR(castRay(w, 0.37, 2.61, 0.0, 30.0), 2.63, 1e-12);
    // Oblique beams hit the same face at 2 / cos(a).
    for (const double a : {0.3, -0.45, 0.6})
        EXPECT_NEAR(castRay(w, 1.0, 2.5, a, 30.0), 2.0 / std::cos(a), 1e-9) << "angle " << a;
    // Backwards: the raster border (x = 0) is a wall.
    EXPECT_NEAR(castRay(w, 1.0, 2.5, M_PI, 30.0), 1.0, 1e-12);
    // Shorter max range: no return.
    EXPECT_DOUBLE_EQ(castRay(w, 1.0, 2.5, 0.0, 1.5), 1.5);
}

TEST(Lidar, NoiselessScanMatchesRayCastingAndFlagsNoReturn) {
    const World w = wallWorld();
    LidarParams p;
    p.beams = 181;
    p.fov = M_PI;
    p.range_noise = 0.0;
    p.max_range = 2.5;
    filter::Random rng(3);
    const io::Scan s = simulateScan(w, p, {1.0, 2.5, 0.0}, 12.5, rng);
    ASSERT_EQ(s.size(), 181u);
    EXPECT_DOUBLE_EQ(s.timestamp, 12.5);
    EXPECT_NEAR(s.angle(0), -M_PI / 2, 1e-6);
    EXPECT_NEAR(s.angle(180), M_PI / 2, 1e-5);
    EXPECT_TRUE(s.valid[90]);
    EXPECT_NEAR(s.ranges[90], 2.0f, 1e-6);
    // Beam 0 points at -90 deg: the border at y = 0 is 2.5 m away, at max_range: no return.
    EXPECT_FALSE(s.valid[0]);
    EXPECT_TRUE(s.valid[100]);
    EXPECT_NEAR(s.ranges[100], 2.0 / std::cos(10 * M_PI / 180), 1e-5);
    // 45 deg: the wall is 2.83 m away, beyond max_range 2.5: no return.
    EXPECT_FALSE(s.valid[135]);
    EXPECT_FLOAT_EQ(s.ranges[135], 2.5f);
}

TEST(Lidar, NoiseDropoutsAndSpuriousReturnsFollowTheirParameters) {
    const World w = wallWorld();
    LidarParams p;
    p.beams = 21;
    p.fov = 0.2;
    p.range_noise = 0.02;
    filter::Random rng(11);
    double sum = 0, sum2 = 0;
    int n = 0;
    for (int i = 0; i < 200; ++i) {
        const io::Scan s = simulateScan(w, p, {1.0, 2.5, 0.0}, 0.0, rng);
        for (std::size_t k = 0; k < s.size(); ++k) {
            const double e = s.ranges[k] - 2.0 / std::cos(s.angle(k));
            sum += e;
            sum2 += e * e;
            ++n;
        }
    }
    const double mean = sum / n, sd = std::sqrt(sum2 / n - mean * mean);
    EXPECT_NEAR(mean, 0.0, 0.002);
    EXPECT_NEAR(sd, 0.02, 0.002) << "range noise sigma";

    p.range_noise = 0.0;
    p.dropout = 0.3;
    int missing = 0;
    for (int i = 0; i < 200; ++i) {
        const io::Scan s = simulateScan(w, p, {1.0, 2.5, 0.0}, 0.0, rng);
        for (std::size_t k = 0; k < s.size(); ++k) missing += s.valid[k] ? 0 : 1;
    }
    EXPECT_NEAR(missing / 4200.0, 0.3, 0.03) << "dropout fraction";

    p.dropout = 0.0;
    p.spurious = 1.0;
    const io::Scan s = simulateScan(w, p, {1.0, 2.5, 0.0}, 0.0, rng);
    for (std::size_t k = 0; k < s.size(); ++k) {
        EXPECT_TRUE(s.valid[k]);
        EXPECT_LT(s.ranges[k], 2.0 / std::cos(s.angle(k)));  // always short
    }
}

TEST(Lidar, SameSeedSameScan) {
    const World w = wallWorld();
    LidarParams p;
    p.dropout = 0.1;
    p.spurious = 0.05;
    filter::Random a(5), b(5);
    const io::Scan s1 = simulateScan(w, p, {1.2, 0.8, 0.3}, 0.0, a);
    const io::Scan s2 = simulateScan(w, p, {1.2, 0.8, 0.3}, 0.0, b);
    EXPECT_EQ(s1.ranges, s2.ranges);
    EXPECT_EQ(s1.valid, s2.valid);
}

}  // namespace
}  // namespace rbpf::sim
