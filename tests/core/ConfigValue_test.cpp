// One message format for every configuration: a bad value in a map, live, sim or bench config
// reads "<file>: <key path>: '<text>' is not a number" (and the like for integers, booleans,
// choices and unknown keys), whichever reader found it.
#include "TempDir.h"

#include <rbpf/bench/BenchSpec.h>
#include <rbpf/core/ConfigValue.h>
#include <rbpf/core/Errors.h>
#include <rbpf/live/LiveConfig.h>
#include <rbpf/run/MapConfig.h>
#include <rbpf/sim/SimConfig.h>

#include <gtest/gtest.h>

#include <functional>

using namespace rbpf;

namespace {

std::string errorOf(const std::function<void()>& f) {
    try {
        f();
    } catch (const ConfigError& e) {
        return e.what();
    }
    return "(no error)";
}

}  // namespace

TEST(ConfigValue, CheckedValuesNameTheKey) {
    EXPECT_EQ(config::toReal("0.25", "a.b"), 0.25);
    EXPECT_EQ(errorOf([] { config::toReal("nan", "a.b"); }), "a.b: 'nan' is not a number");
    EXPECT_EQ(config::toInteger("7", "n", 1, 9), 7);
    EXPECT_EQ(errorOf([] { config::toInteger("2.5", "n", 1, 9); }),
              "n: '2.5' is not an integer in [1, 9]");
    EXPECT_EQ(errorOf([] { config::toInteger("0", "n", 1); }), "n: '0' is not an integer >= 1");
    EXPECT_EQ(errorOf([] { config::toInteger("1e30", "n"); }), "n: '1e30' is not an integer");
    EXPECT_TRUE(config::toBool("on", "f"));
    EXPECT_EQ(errorOf([] { config::toBool("maybe", "f"); }), "f: 'maybe' is not a boolean");
    EXPECT_EQ(config::toChoice("sf", "k", {"obs", "sf"}), "sf");
    EXPECT_EQ(errorOf([] {
                  config::toChoice("x", "k", {"obs", "sf"});
              }),
              "k: 'x' is not one of: obs, sf");
    EXPECT_EQ(errorOf([] {
                  config::unknownKey("s.k", {"a", "b"});
              }),
              "s.k: unknown key (known: a, b)");
}

TEST(ConfigValue, EveryConfigFileReportsABadValueTheSameWay) {
    test::TempDir dir;
    const std::string map = dir.write("map.yaml", "source: {max_speed: fast}\n");
    EXPECT_EQ(errorOf([&] { run::MapConfig().applyYamlFile(map); }),
              map + ": source.max_speed: 'fast' is not a number");
    const std::string live = dir.write("live.yaml", "simulated: true\nsource: {max_speed: fast}\n");
    EXPECT_EQ(errorOf([&] { live::LiveConfig().applyYamlFile(live); }),
              live + ": source.max_speed: 'fast' is not a number");
    const std::string teleop = dir.write("teleop.yaml", "teleop: {max_linear: fast}\n");
    EXPECT_EQ(errorOf([&] { live::LiveConfig().applyYamlFile(teleop); }),
              teleop + ": teleop.max_linear: 'fast' is not a number");
    const std::string sim = dir.write("sim.yaml", "speed: fast\n");
    EXPECT_EQ(errorOf([&] { sim::SimConfig().applyYamlFile(sim); }),
              sim + ": speed: 'fast' is not a number");
    const std::string bench = dir.write(
        "bench.yaml",
        "name: b\ndatasets: [{radish: intel}]\nfilters: [{filter: basic}]\nparticles: [8]\n"
        "seeds: [1]\ntarget: {metric: ate_rmse_m, at_most: fast}\n");
    EXPECT_EQ(errorOf([&] { bench::loadBenchSpec(bench); }),
              bench + ": target.at_most: 'fast' is not a number");
    const std::string unknown = dir.write("unknown.yaml", "filter: {partikles: 3}\n");
    EXPECT_EQ(errorOf([&] {
                  run::MapConfig().applyYamlFile(unknown);
              }).rfind(unknown + ": filter.partikles: unknown key (known: ", 0),
              0u);
}
