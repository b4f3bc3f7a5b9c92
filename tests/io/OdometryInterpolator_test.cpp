#include <rbpf/io/OdometryInterpolator.h>

#include <gtest/gtest.h>

#include <cmath>

namespace rbpf::io {
namespace {

Step scanAt(double t) {
    Step s;
    s.timestamp = t;
    return s;
}

TEST(OdometryInterpolator, InterpolatesLinearlyAndAlongTheShortestArc) {
    OdometryInterpolator it;
    it.addOdometry({10.0, {0.0, 0.0, 3.0}});
    it.addScan(scanAt(10.25));
    EXPECT_FALSE(it.hasReady());  // waits for a record at or after its time
    it.addOdometry({11.0, {4.0, -8.0, -3.0}});
    ASSERT_TRUE(it.hasReady());
    const auto s = it.pop();
    ASSERT_TRUE(s && s->has_odometry);
    EXPECT_NEAR(s->odometry.x, 1.0, 1e-12);
    EXPECT_NEAR(s->odometry.y, -2.0, 1e-12);
    // 3.0 -> -3.0 is 2pi-6 ~ 0.283 rad through pi, not -6 rad through 0.
    EXPECT_NEAR(s->odometry.theta, wrapAngle(3.0 + 0.25 * (2 * M_PI - 6.0)), 1e-12);
}

TEST(OdometryInterpolator, ClampsBeforeFirstAndAfterLastRecord) {
    OdometryInterpolator it;
    it.addScan(scanAt(1.0));
    it.addOdometry({2.0, {1.0, 1.0, 0.1}});
    it.addOdometry({3.0, {2.0, 2.0, 0.2}});
    it.addScan(scanAt(3.0));  // exactly at the last record
    it.addScan(scanAt(9.0));  // after it
    const auto a = it.pop();
    const auto b = it.pop();
    EXPECT_FALSE(it.hasReady());
    it.finish();
    const auto c = it.pop();
    ASSERT_TRUE(a && b && c);
    EXPECT_EQ(a->index, 0u);
    EXPECT_EQ(b->index, 1u);
    EXPECT_EQ(c->index, 2u);
    EXPECT_DOUBLE_EQ(a->odometry.x, 1.0);
    EXPECT_DOUBLE_EQ(b->odometry.x, 2.0);
    EXPECT_DOUBLE_EQ(c->odometry.theta, 0.2);
    EXPECT_FALSE(it.pop());
}

TEST(OdometryInterpolator, ManyScansBetweenTwoRecordsAreExact) {
    OdometryInterpolator it;
    it.addOdometry({0.0, {0.0, 0.0, 0.0}});
    for (int i = 1; i < 10; ++i) it.addScan(scanAt(0.1 * i));
    it.addOdometry({1.0, {10.0, 5.0, 1.0}});
    for (int i = 1; i < 10; ++i) {
        const auto s = it.pop();
        ASSERT_TRUE(s);
        EXPECT_NEAR(s->odometry.x, i, 1e-9);
        EXPECT_NEAR(s->odometry.y, 0.5 * i, 1e-9);
        EXPECT_NEAR(s->odometry.theta, 0.1 * i, 1e-9);
    }
}

TEST(OdometryInterpolator, WithoutOdometryReleasesAtFinishOrWhenTheBufferIsFull) {
    OdometryInterpolator it(3);
    for (int i = 0; i < 4; ++i) it.addScan(scanAt(i));
    ASSERT_TRUE(it.hasReady());  // 4 > 3 waiting
    const auto s = it.pop();
    ASSERT_TRUE(s);
    EXPECT_FALSE(s->has_odometry);
    EXPECT_FALSE(it.hasReady());
    it.finish();
    int n = 0;
    while (it.pop()) ++n;
    EXPECT_EQ(n, 3);
}

TEST(OdometryInterpolator, ARecordSteppingBackInTimeStartsANewTimeLine) {
    // intel's clock steps back 0.114 s at ODOM line 594; the scans on either side of the step
    // each pair with the records of their own time line.
    OdometryInterpolator it;
    it.addOdometry({4.0, {0.0, 0.0, 0.0}});
    it.addOdometry({5.0, {1.0, 0.0, 0.0}});
    it.addScan(scanAt(5.5));
    EXPECT_FALSE(it.hasReady()) << "waits for a record at or after 5.5";
    it.addOdometry({4.2, {9.0, 0.0, 0.5}});
    const auto before = it.pop();
    ASSERT_TRUE(before && before->has_odometry);
    EXPECT_DOUBLE_EQ(before->odometry.x, 1.0) << "the old time line's last record";
    it.addScan(scanAt(4.2));
    const auto at = it.pop();
    ASSERT_TRUE(at && at->has_odometry);
    EXPECT_DOUBLE_EQ(at->odometry.x, 9.0);
    EXPECT_DOUBLE_EQ(at->odometry.theta, 0.5);
    it.addOdometry({4.4, {11.0, 0.0, 0.5}});
    it.addScan(scanAt(4.3));
    const auto between = it.pop();
    ASSERT_TRUE(between && between->has_odometry);
    EXPECT_NEAR(between->odometry.x, 10.0, 1e-9) << "interpolated on the new time line";
    EXPECT_EQ(it.odometryCount(), 4u);
}

TEST(OdometryInterpolator, OfRecordsSharingATimeTheLatestCounts) {
    // Every message stamped 0, each scan read after its own odometry.
    OdometryInterpolator it;
    for (int k = 0; k < 3; ++k) {
        it.addOdometry({0.0, {static_cast<double>(k), 0.0, 0.1 * k}});
        it.addScan(scanAt(0.0));
        const auto s = it.pop();
        ASSERT_TRUE(s && s->has_odometry) << k;
        EXPECT_DOUBLE_EQ(s->odometry.x, k) << k;
        EXPECT_DOUBLE_EQ(s->odometry.theta, 0.1 * k) << k;
    }
}

}  // namespace
}  // namespace rbpf::io
