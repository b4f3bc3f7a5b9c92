// LiveConfig::applyYamlFile: the top-level keys of an `rbpf live` config file.
#include <rbpf/core/Errors.h>
#include <rbpf/live/LiveConfig.h>

#include <gtest/gtest.h>

#include "TempDir.h"

#include <string>
#include <utility>

using rbpf::live::LiveConfig;
using rbpf::test::TempDir;

TEST(LiveConfig, SimulatedTakesEveryBooleanSpellingAndNamesTheFileOtherwise) {
    TempDir dir;
    const auto read = [&dir](const std::string& value, bool before) {
        LiveConfig c;
        c.simulated = before;
        c.applyYamlFile(dir.write("live.yaml", "simulated: " + value + "\n"));
        return c.simulated;
    };
    for (const char* v : {"true", "yes", "on", "1", "True"}) EXPECT_TRUE(read(v, false)) << v;
    for (const char* v : {"false", "no", "off", "0", "FALSE"}) EXPECT_FALSE(read(v, true)) << v;
    for (const char* v : {"maybe", "2", "[true]", "{a: 1}"}) {
        try {
            read(v, false);
            ADD_FAILURE() << "accepted " << v;
        } catch (const rbpf::ConfigError& e) {
            EXPECT_NE(std::string(e.what()).find(dir.file("live.yaml") + ": simulated: "),
                      std::string::npos)
                << e.what();
        }
    }
}

TEST(LiveConfig, TeleopLimitsAreReadAndBadOnesNameTheKey) {
    TempDir dir;
    LiveConfig c;
    c.applyYamlFile(
        dir.write("live.yaml", "teleop: {max_linear: 0.3, max_angular: 1.25, deadman_s: 0.4}\n"));
    EXPECT_DOUBLE_EQ(c.teleop.max_linear, 0.3);
    EXPECT_DOUBLE_EQ(c.teleop.max_angular, 1.25);
    EXPECT_DOUBLE_EQ(c.teleop.deadman_s, 0.4);
    const std::string file = dir.file("bad.yaml");
    const std::pair<const char*, const char*> bad[] = {
        {"teleop: {max_speed: 1}\n", ": teleop.max_speed: unknown key"},
        {"teleop: {max_linear: 0}\n", ": teleop.max_linear: must be > 0"},
        {"teleop: {deadman_s: -1}\n", ": teleop.deadman_s: must be > 0"},
        {"teleop: {max_angular: fast}\n", ": teleop.max_angular: 'fast' is not a number"},
        {"teleop: {max_linear: [1]}\n", ": teleop.max_linear: must be a scalar"},
        {"teleop: 3\n", ": teleop: must be a mapping"},
    };
    for (const auto& [text, expected] : bad) {
        try {
            LiveConfig d;
            d.applyYamlFile(dir.write("bad.yaml", text));
            ADD_FAILURE() << "accepted " << text;
        } catch (const rbpf::ConfigError& e) {
            EXPECT_NE(std::string(e.what()).find(file + expected), std::string::npos) << e.what();
        }
    }
}
