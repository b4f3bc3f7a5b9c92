// The simulated robot's configuration section: whole numbers stay whole and in range, and every
// error names the key path.
#include <rbpf/live/SimulatedRobot.h>

#include <gtest/gtest.h>

#include "ConfigErrorOf.h"

using mrpt::containers::yaml;
using rbpf::live::SimulatedRobotParams;

namespace {
std::string errorOf(const std::string& text) {
    return rbpf::test::configErrorOf<SimulatedRobotParams>(text, "simulation");
}
}  // namespace

TEST(SimulatedRobotParams, ReadsWholeNumbers) {
    const auto p = SimulatedRobotParams::fromYaml(
        yaml::FromText("laps: 3\nworld_seed: 12\nnoise_seed: 0\nlidar_port: 65535\n"));
    EXPECT_EQ(p.laps, 3);
    EXPECT_EQ(p.world_seed, 12u);
    EXPECT_EQ(p.noise_seed, 0u);
    EXPECT_EQ(p.lidar_port, 65535u);
}

// Each was once cast from a double: 2.5 laps ran 2, port 70000 listened on 4464, and a negative
// seed was undefined behaviour.
TEST(SimulatedRobotParams, FractionsAndOutOfRangeNumbersNameTheKey) {
    const struct {
        const char* text;
        const char* message;
    } cases[] = {
        {"laps: 2.5\n", "simulation.laps: '2.5' is not an integer in [1, 1000000]"},
        {"laps: 0\n", "simulation.laps: '0' is not an integer in [1, 1000000]"},
        {"lidar_port: 70000\n", "simulation.lidar_port: '70000' is not an integer in [0, 65535]"},
        {"noise_seed: -1\n", "simulation.noise_seed: '-1' is not an integer >= 0"},
        {"world_seed: 1e30\n", "simulation.world_seed: '1e30' is not an integer >= 0"},
        {"speed: fast\n", "simulation.speed: 'fast' is not a number"},
        {"sped: 0.3\n", "simulation.sped: unknown key"},
        {"laps: [1, 2]\n", "simulation.laps: must be a scalar"},
    };
    for (const auto& c : cases)
        EXPECT_NE(errorOf(c.text).find(c.message), std::string::npos)
            << c.text << " gave: " << errorOf(c.text);
}
