#include "TempDir.h"

#include <rbpf/core/Errors.h>
#include <rbpf/eval/TrajectoryIO.h>
#include <rbpf/export/TrajectoryWriter.h>

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

using rbpf::TimedPose;
using rbpf::test::TempDir;

namespace {

std::vector<std::string> lines(const std::string& path) {
    std::ifstream in(path);
    std::vector<std::string> out;
    for (std::string l; std::getline(in, l);) out.push_back(l);
    return out;
}

const std::vector<TimedPose> kPoses = {{1234567890.123456, {1.5, -2.25, 0.1}},
                                       {1234567890.223456, {-0.000001, 3.0, M_PI / 2}},
                                       {1234567891.0, {10.0, 20.0, -3.0}}};

}  // namespace

TEST(TrajectoryWriter, WritesSixDecimalsThatReadBack) {
    const TempDir dir;
    const std::string p = dir.file("traj.txt");
    rbpf::exporter::writeTrajectory(p, kPoses);
    const auto l = lines(p);
    ASSERT_EQ(l.size(), 4u);
    EXPECT_EQ(l[0].front(), '#');
    EXPECT_EQ(l[1], "1234567890.123456 1.500000 -2.250000 0.100000");
    EXPECT_EQ(l[2], "1234567890.223456 -0.000001 3.000000 1.570796");
    const auto back = rbpf::eval::readTrajectory(p);
    ASSERT_EQ(back.size(), kPoses.size());
    for (std::size_t i = 0; i < back.size(); ++i) {
        EXPECT_NEAR(back[i].t, kPoses[i].t, 1e-6);
        EXPECT_NEAR(back[i].pose.x, kPoses[i].pose.x, 1e-6);
        EXPECT_NEAR(back[i].pose.theta, kPoses[i].pose.theta, 1e-6);
    }
}

TEST(TrajectoryWriter, TumHasUnitQuaternionAboutZ) {
    const TempDir dir;
    const std::string p = dir.file("traj.tum");
    rbpf::exporter::writeTum(p, kPoses);
    const auto l = lines(p);
    ASSERT_EQ(l.size(), 4u);
    std::istringstream in(l[2]);
    double t, x, y, z, qx, qy, qz, qw;
    in >> t >> x >> y >> z >> qx >> qy >> qz >> qw;
    ASSERT_TRUE(in);
    EXPECT_NEAR(t, kPoses[1].t, 1e-6);
    EXPECT_EQ(z, 0.0);
    EXPECT_EQ(qx, 0.0);
    EXPECT_EQ(qy, 0.0);
    EXPECT_NEAR(qz, std::sqrt(0.5), 1e-9);
    EXPECT_NEAR(qw, std::sqrt(0.5), 1e-9);
    std::istringstream last(l[3]);
    last >> t >> x >> y >> z >> qx >> qy >> qz >> qw;
    EXPECT_NEAR(2.0 * std::atan2(qz, qw), -3.0, 1e-8);
}

TEST(TrajectoryWriter, UnwritablePathIsIoErrorNamingIt) {
    const std::string p = "/nonexistent-dir/traj.txt";
    try {
        rbpf::exporter::writeTrajectory(p, kPoses);
        FAIL() << "no IoError";
    } catch (const rbpf::IoError& e) {
        EXPECT_EQ(std::string(e.what()).rfind(p + ": ", 0), 0u) << e.what();
    }
    EXPECT_THROW(rbpf::exporter::writeTum(p, kPoses), rbpf::IoError);
}
