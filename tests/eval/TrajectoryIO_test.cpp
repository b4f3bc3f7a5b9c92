#include "TempDir.h"

#include <rbpf/core/Errors.h>
#include <rbpf/eval/TrajectoryIO.h>

#include <gtest/gtest.h>

#include <string>

using rbpf::IoError;
using rbpf::eval::readRelations;
using rbpf::eval::readTrajectory;
using rbpf::test::TempDir;

namespace {

// The IoError message of `f()`, or "" when it does not throw one.
template <typename F>
std::string ioErrorOf(F f) {
    try {
        f();
    } catch (const IoError& e) {
        return e.what();
    }
    return "";
}

}  // namespace

TEST(TrajectoryIO, ReadsPosesSkippingCommentsAndBlankLines) {
    TempDir dir;
    const std::string p = dir.write("t.txt",
                                    "# timestamp x y theta\n"
                                    "\n"
                                    "1.5 0.25 -0.5 0.1   # trailing comment\n"
                                    "   \t\n"
                                    "2.000001 1e-3 2 -3.0\n");
    const auto poses = readTrajectory(p);
    ASSERT_EQ(poses.size(), 2u);
    EXPECT_DOUBLE_EQ(poses[0].t, 1.5);
    EXPECT_DOUBLE_EQ(poses[0].pose.x, 0.25);
    EXPECT_DOUBLE_EQ(poses[0].pose.y, -0.5);
    EXPECT_DOUBLE_EQ(poses[0].pose.theta, 0.1);
    EXPECT_DOUBLE_EQ(poses[1].t, 2.000001);
    EXPECT_DOUBLE_EQ(poses[1].pose.x, 1e-3);
    EXPECT_DOUBLE_EQ(poses[1].pose.theta, -3.0);
}

TEST(TrajectoryIO, EmptyFileGivesNoPoses) {
    TempDir dir;
    EXPECT_TRUE(readTrajectory(dir.write("e.txt", "# nothing\n")).empty());
}

TEST(TrajectoryIO, BadNumberNamesFileAndLine) {
    TempDir dir;
    const std::string p = dir.write("bad.txt", "# header\n1 2 3 4\n2 2 abc 4\n");
    const std::string msg = ioErrorOf([&] { readTrajectory(p); });
    EXPECT_NE(msg.find(p + ":3:"), std::string::npos) << msg;
    EXPECT_NE(msg.find("abc"), std::string::npos) << msg;
}

TEST(TrajectoryIO, WrongColumnCountNamesFileAndLine) {
    TempDir dir;
    const std::string few = dir.write("few.txt", "1 2 3 4\n\n2 3 4\n");
    std::string msg = ioErrorOf([&] { readTrajectory(few); });
    EXPECT_NE(msg.find(few + ":3:"), std::string::npos) << msg;
    EXPECT_NE(msg.find("found 3"), std::string::npos) << msg;

    const std::string many = dir.write("many.txt", "1 2 3 4 5\n");
    msg = ioErrorOf([&] { readTrajectory(many); });
    EXPECT_NE(msg.find(many + ":1:"), std::string::npos) << msg;
}

TEST(TrajectoryIO, NonFiniteValueIsAnError) {
    TempDir dir;
    const std::string p = dir.write("nan.txt", "1 2 3 4\n2 nan 3 4\n");
    EXPECT_NE(ioErrorOf([&] { readTrajectory(p); }).find(p + ":2:"), std::string::npos);
    const std::string q = dir.write("inf.txt", "1 2 inf 4\n");
    EXPECT_NE(ioErrorOf([&] { readTrajectory(q); }).find(q + ":1:"), std::string::npos);
}

TEST(TrajectoryIO, MissingFileNamesTheFile) {
    const std::string p = "/nonexistent/dir/trajectory.txt";
    const std::string msg = ioErrorOf([&] { readTrajectory(p); });
    EXPECT_EQ(msg.rfind(p + ": ", 0), 0u) << msg;
}

TEST(TrajectoryIO, ReadsKummerleRelations) {
    TempDir dir;
    const std::string p = dir.write("r.relations",
                                    "# t1 t2 x y z roll pitch yaw\n"
                                    "32.9068 35.1051 0.100571 -0.035326 0 0 0 -0.584138\n"
                                    "1 2 3 4 9 9 9 0.5\n");
    const auto rel = readRelations(p);
    ASSERT_EQ(rel.size(), 2u);
    EXPECT_DOUBLE_EQ(rel[0].t1, 32.9068);
    EXPECT_DOUBLE_EQ(rel[0].t2, 35.1051);
    EXPECT_DOUBLE_EQ(rel[0].delta.x, 0.100571);
    EXPECT_DOUBLE_EQ(rel[0].delta.y, -0.035326);
    EXPECT_DOUBLE_EQ(rel[0].delta.theta, -0.584138);
    // z, roll and pitch are read but ignored; yaw is the 8th column.
    EXPECT_DOUBLE_EQ(rel[1].delta.x, 3.0);
    EXPECT_DOUBLE_EQ(rel[1].delta.theta, 0.5);
}

TEST(TrajectoryIO, RelationWithMissingColumnsNamesLine) {
    TempDir dir;
    const std::string p = dir.write("r.relations", "1 2 3 4 0 0 0 0\n1 2 3 4 0 0 0\n");
    const std::string msg = ioErrorOf([&] { readRelations(p); });
    EXPECT_NE(msg.find(p + ":2:"), std::string::npos) << msg;
    EXPECT_NE(msg.find("t1 t2 x y z roll pitch yaw"), std::string::npos) << msg;
}
