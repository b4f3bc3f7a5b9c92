// The driver's configuration: YAML in and out, errors naming the key path.
#include <rbpf/live/KobukiDriverParams.h>

#include <gtest/gtest.h>

#include "ConfigErrorOf.h"

using mrpt::containers::yaml;
using rbpf::live::KobukiDriverParams;

namespace {
std::string errorOf(const std::string& text) {
    return rbpf::test::configErrorOf<KobukiDriverParams>(text, "live.kobuki");
}
}  // namespace

TEST(KobukiDriverParams, NullNodeGivesDefaults) {
    const KobukiDriverParams p = KobukiDriverParams::fromYaml(yaml());
    EXPECT_EQ(p.port, "/dev/kobuki");
    EXPECT_TRUE(p.use_gyro_heading);
    EXPECT_DOUBLE_EQ(p.lost_timeout_s, 0.5);
}

TEST(KobukiDriverParams, ReadsKeysAndRoundTrips) {
    const KobukiDriverParams p = KobukiDriverParams::fromYaml(
        yaml::FromText("port: /dev/ttyUSB0\nuse_gyro_heading: false\nlost_timeout_s: 0.25\n"
                       "max_queued_samples: 500\nbattery_low_v: 14.5\n"));
    EXPECT_EQ(p.port, "/dev/ttyUSB0");
    EXPECT_FALSE(p.use_gyro_heading);
    EXPECT_DOUBLE_EQ(p.lost_timeout_s, 0.25);
    EXPECT_EQ(p.max_queued_samples, 500u);
    EXPECT_DOUBLE_EQ(p.battery_low_v, 14.5);
    const KobukiDriverParams back = KobukiDriverParams::fromYaml(p.toYaml());
    EXPECT_EQ(back.port, p.port);
    EXPECT_EQ(back.use_gyro_heading, p.use_gyro_heading);
    EXPECT_DOUBLE_EQ(back.lost_timeout_s, p.lost_timeout_s);
    EXPECT_EQ(back.max_queued_samples, p.max_queued_samples);
    EXPECT_DOUBLE_EQ(back.battery_low_v, p.battery_low_v);
    EXPECT_DOUBLE_EQ(back.command_timeout_s, p.command_timeout_s);
}

TEST(KobukiDriverParams, ErrorsNameTheKeyPath) {
    EXPECT_NE(errorOf("prot: /dev/x\n").find("live.kobuki.prot: unknown key"), std::string::npos);
    EXPECT_NE(errorOf("lost_timeout_s: soon\n").find("live.kobuki.lost_timeout_s"),
              std::string::npos);
    EXPECT_NE(errorOf("lost_timeout_s: -1\n").find("live.kobuki.lost_timeout_s: must be > 0"),
              std::string::npos);
    EXPECT_NE(errorOf("use_gyro_heading: maybe\n").find("live.kobuki.use_gyro_heading"),
              std::string::npos);
    EXPECT_NE(errorOf("battery_low_v: 17\n").find("live.kobuki.battery_"), std::string::npos);
    EXPECT_NE(errorOf("port: [a, b]\n").find("live.kobuki.port: must be a scalar"),
              std::string::npos);
    // Not numbers, though strtod reads a number at their start or calls them one.
    for (const char* v : {"nan", "inf", "0.5s", "1e999"})
        EXPECT_NE(errorOf(std::string("lost_timeout_s: ") + v + "\n")
                      .find("live.kobuki.lost_timeout_s: '" + std::string(v) + "' is not a number"),
                  std::string::npos)
            << v;
    for (const char* v : {"99999999999999999999", "0", "-3", "2.5", "20000000"})
        EXPECT_NE(errorOf(std::string("max_queued_samples: ") + v + "\n")
                      .find("live.kobuki.max_queued_samples"),
                  std::string::npos)
            << v;
}
