// Walls stop the simulated base: driven through the real KobukiDriver at a wall, it halts where
// its disc touches it, the bumper facing the wall reads pressed (and the driver then refuses
// forward motion), and backing away frees it. First against a straight wall met at an angle,
// then the live simulated robot against the nearest wall of its lab. Tours must fit the base.
#include <rbpf/core/Errors.h>
#include <rbpf/live/KobukiDriver.h>
#include <rbpf/live/SimulatedKobuki.h>
#include <rbpf/live/SimulatedRobot.h>
#include <rbpf/sim/Lidar.h>
#include <rbpf/sim/WorldGenerator.h>

#include <gtest/gtest.h>

#include "Eventually.h"
#include "KobukiTestLink.h"

#include <cmath>

using namespace rbpf::live;
using rbpf::Pose2;
using rbpf::test::eventually;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kRadius = kobuki::kBaseRadius;

using test::connected;
using test::paramsFor;

// Waits for the bumper to read `flags` in the driver and the driver to have sent a stop.
bool pressedAndRefused(const KobukiDriver& d, std::uint8_t flags) {
    return d.waitUntil(
        [flags](const KobukiDriverStatus& s) {
            return s.safety.bumper == flags && s.safety.forward_blocked &&
                   s.last_sent == kobuki::BaseControl{};
        },
        5.0);
}

// The nearest wall seen from (x, y): its distance along the shortest of 360 rays, and that ray.
struct NearestWall {
    double distance = 1e9, bearing = 0.0;
};
NearestWall nearestWall(const rbpf::sim::World& world, double x, double y) {
    NearestWall n;
    for (int k = 0; k < 360; ++k) {
        const double a = k * kPi / 180.0;
        const double d = rbpf::sim::castRay(world, x, y, a, 10.0);
        if (d < n.distance) n = {d, a};
    }
    return n;
}

}  // namespace

// The wall x = 1 met 40 deg off square: it lies 40 deg to the base's right, so the right bumper.
TEST(SimulatedWalls, TheBaseStopsAtAWallWithTheBumperFacingItPressed) {
    SimulatedKobukiOptions opt;
    opt.collides = [](const Pose2& p) { return p.x + kRadius > 1.0; };
    SimulatedKobuki sim(opt);
    const double heading = 40.0 * kPi / 180.0;
    sim.withBase([&](kobuki::SimulatedBase& b) { b.setPose({0.6, 0.0, heading}); });
    sim.start();
    KobukiDriver driver(paramsFor(sim));
    driver.start();
    ASSERT_TRUE(connected(driver));

    driver.setVelocity(0.3, 0.0);
    ASSERT_TRUE(pressedAndRefused(driver, 0x01)) << "bumper " << int(driver.status().safety.bumper);
    const Pose2 stopped = sim.truePose();
    EXPECT_NEAR(stopped.x, 1.0 - kRadius, 1e-4) << "touching the wall, not through it";
    EXPECT_NEAR(stopped.y, (stopped.x - 0.6) * std::tan(heading), 1e-4) << "on its line";
    // Pushed on, it stays: the driver refuses, and a raw forward command stalls at the wall.
    driver.setBaseControl({300, 0});
    ASSERT_TRUE(eventually([&] { return sim.lastCommand() == kobuki::BaseControl{300, 0}; }, 2.0));
    const auto ticks = sim.stats().ticks;
    ASSERT_TRUE(eventually([&] { return sim.stats().ticks >= ticks + 10; }, 2.0));
    EXPECT_LE(sim.truePose().x, 1.0 - kRadius + 1e-9);

    driver.setVelocity(-0.1, 0.0);  // backing away is allowed, and frees the bumper
    ASSERT_TRUE(eventually([&] { return sim.truePose().x < 1.0 - kRadius - 0.01; }, 3.0));
    EXPECT_TRUE(driver.waitUntil(
        [](const KobukiDriverStatus& s) {
            return s.safety.bumper == 0 && !s.safety.forward_blocked;
        },
        2.0));
    driver.stopMotion();
    driver.stop();
    sim.stop();
}

// The live simulated robot, turned to face the nearest wall of the lab from its start, drives
// into it: the centre bumper, and the disc touching the world's walls without overlapping them.
TEST(SimulatedWalls, TheSimulatedRobotCannotDriveThroughTheLabsWalls) {
    SimulatedRobot robot(SimulatedRobotParams{});
    const auto& world = robot.world();
    const Pose2 start = robot.startPose();
    const NearestWall wall = nearestWall(world, start.x, start.y);
    const double nearest = wall.distance, facing = wall.bearing;
    ASSERT_GT(nearest, kRadius + 0.05) << "the tour starts clear of walls";
    ASSERT_LT(nearest, 2.0);
    robot.start();
    robot.kobuki().withBase([&](kobuki::SimulatedBase& b) {
        b.setPose({start.x, start.y, facing});
    });
    KobukiDriverParams p;
    p.port = robot.kobukiPort();
    KobukiDriver driver(p);
    driver.start();
    ASSERT_TRUE(connected(driver));

    driver.setVelocity(0.3, 0.0);
    ASSERT_TRUE(pressedAndRefused(driver, 0x02)) << "bumper " << int(driver.status().safety.bumper);
    const Pose2 stopped = robot.truePose();
    const double travelled = std::hypot(stopped.x - start.x, stopped.y - start.y);
    std::printf("lab: wall %.3f m ahead, stopped after %.4f m\n", nearest, travelled);
    EXPECT_FALSE(rbpf::sim::discHitsWall(world, stopped.x, stopped.y, kRadius));
    EXPECT_TRUE(rbpf::sim::discHitsWall(world, stopped.x, stopped.y, kRadius + 0.002));
    // Straight at the wall's nearest point: the travel is the gap (one ray cell's slack).
    EXPECT_NEAR(travelled, nearest - kRadius, world.resolution);
    driver.stopMotion();
    driver.stop();
    robot.stop();
}

// The explored tour of every world keeps the whole base clear; a tour that does not is refused
// before anything starts, naming the key and the waypoint.
TEST(SimulatedWalls, ToursMustKeepTheWholeBaseOffTheWalls) {
    for (const auto& name : rbpf::sim::worldPresetNames()) {
        SimulatedRobotParams p;
        p.world = name;
        EXPECT_NO_THROW(SimulatedRobot{p}) << name;
    }
    const SimulatedRobot lab(SimulatedRobotParams{});
    const Pose2 start = lab.startPose();
    const NearestWall wall = nearestWall(lab.world(), start.x, start.y);
    SimulatedRobotParams p;
    // 0.1 m short of the wall: the centre is free, the base's disc is not.
    const double reach = wall.distance - 0.1;
    p.waypoints = {
        {start.x, start.y},
        {start.x + reach * std::cos(wall.bearing), start.y + reach * std::sin(wall.bearing)}};
    try {
        SimulatedRobot robot(p);
        FAIL() << "no ConfigError";
    } catch (const rbpf::ConfigError& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("simulation.waypoints: the robot at waypoint 2 ("), std::string::npos)
            << what;
        EXPECT_NE(what.find("closer to a wall than the robot's radius, 0.176 m"), std::string::npos)
            << what;
    }
}
