// MapConfig's effective configuration (--print-config, report.json) is YAML that reads back to
// the same run, whatever text the filter name and parameters hold; values that YAML cannot
// carry are refused where they are given.
#include <rbpf/core/ConfigValue.h>
#include <rbpf/core/Errors.h>
#include <rbpf/run/MapConfig.h>

#include <gtest/gtest.h>

#include "TempDir.h"

#include <string>
#include <vector>

namespace rbpf::run {
namespace {

const std::vector<ParamSpec> kSpecs = {
    ParamSpec::real("resolution", 0.05, 0.001, 1.0, "m"),
    ParamSpec::text("label", "plain", "free text"),
    ParamSpec::text("path", "", "free text"),
};

TEST(MapConfig, PrintedConfigReadsBackToTheSameRunWhateverTheTextHolds) {
    MapConfig config;
    config.filter = "my: filter #1";
    config.applySet("label=a: b, [c] {d} #e 'f' \"g\" \\ h\ti");
    config.applySet("path=-leading dash");
    config.applySet("resolution=0.125");
    const ParamSet resolved = config.resolveParams(kSpecs);

    test::TempDir dir;
    MapConfig again;
    again.applyYamlFile(dir.write("printed.yaml", config.toYaml(resolved)));
    EXPECT_EQ(again.filter, config.filter);
    EXPECT_EQ(again.resolveParams(kSpecs).values(), resolved.values());
    EXPECT_EQ(again.resolveParams(kSpecs).getString("label"), "a: b, [c] {d} #e 'f' \"g\" \\ h\ti");
}

TEST(MapConfig, TextThatIsNotUtf8IsRefusedWhereItIsGiven) {
    MapConfig config;
    try {
        config.applySet("label=caf\xe9");
        FAIL() << "accepted";
    } catch (const ConfigError& e) {
        EXPECT_EQ(std::string(e.what()), "--set: filter.params.label: is not UTF-8 text");
    }
    EXPECT_NO_THROW(config.applySet("label=caf\xc3\xa9"));
}

TEST(YamlScalar, IsPlainOnlyWhenNothingElseCanBeMeant) {
    EXPECT_EQ(config::yamlScalar("annealed-ga"), "annealed-ga");
    EXPECT_EQ(config::yamlScalar("0.05"), "0.05");
    EXPECT_EQ(config::yamlScalar(""), "\"\"");
    EXPECT_EQ(config::yamlScalar("~"), "\"~\"");
    EXPECT_EQ(config::yamlScalar("null"), "\"null\"");
    EXPECT_EQ(config::yamlScalar("-x"), "\"-x\"");
    EXPECT_EQ(config::yamlScalar("a b"), "\"a b\"");
    EXPECT_EQ(config::yamlScalar("q\"\\\n"), "\"q\\\"\\\\\\x0A\"");
}

TEST(IsUtf8, AcceptsWellFormedTextOnly) {
    EXPECT_TRUE(config::isUtf8("plain ascii"));
    EXPECT_TRUE(config::isUtf8("\xc3\xa9\xe2\x82\xac\xf0\x9f\x98\x80"));  // é € 😀
    EXPECT_FALSE(config::isUtf8("\xe9"));                                 // Latin-1 é
    EXPECT_FALSE(config::isUtf8("\xc3"));                                 // cut short
    EXPECT_FALSE(config::isUtf8("\xc0\xaf"));                             // overlong '/'
    EXPECT_FALSE(config::isUtf8("\xed\xa0\x80"));                         // a surrogate
    EXPECT_FALSE(config::isUtf8("\xf4\x90\x80\x80"));                     // beyond U+10FFFF
}

}  // namespace
}  // namespace rbpf::run
