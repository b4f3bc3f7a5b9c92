// LiveConfig::applyYamlFile: the top-level keys of an `rbpf live` config file.
#include <rbpf/core/Errors.h>
#include <rbpf/live/LiveConfig.h>

#include <gtest/gtest.h>

#include "TempDir.h"

#include <string>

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
            EXPECT_NE(std::string(e.what()).find(dir.file("live.yaml") + ": key 'simulated'"),
                      std::string::npos)
                << e.what();
        }
    }
}
