// Runs the real `rbpf filters` executable against the test plugin folder.

#include "ReadFile.h"
#include "RunCommand.h"
#include "TempDir.h"
#include "TestPlugins.h"

#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cstdlib>

namespace rbpf::plugin {
namespace {

using rbpf::test::shellQuote;
using test::pluginFile;

using rbpf::test::CliRun;

// `env` is a prefix such as "RBPF_PLUGIN_PATH=/x"; stdout and stderr are captured apart.
CliRun runRbpf(const std::string& env, const std::string& args) {
    return rbpf::test::runRbpf(args, env);
}

bool has(const std::string& text, const std::string& part) {
    return text.find(part) != std::string::npos;
}

TEST(FiltersCommand, ListsTestPluginAndWarnsAboutRejectedFiles) {
    const CliRun r =
        runRbpf("RBPF_PLUGIN_PATH=", "filters --plugin-path " + shellQuote(RBPF_TEST_PLUGIN_DIR));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(r.out.rfind("basic  (built-in)\n", 0), 0u) << "built-in first:\n" << r.out;
    EXPECT_TRUE(has(r.out, "recorder  (" + pluginFile("recorder") + ")")) << r.out;
    EXPECT_TRUE(has(r.out, "Records the steps it sees (test plugin)")) << r.out;
    EXPECT_TRUE(has(r.out, "gain         double  default 0.5    range [0, 1]")) << r.out;
    EXPECT_TRUE(has(r.out, "fail_create  bool    default false")) << r.out;
    EXPECT_TRUE(has(r.out, "reported back as the diagnostic \"gain\"")) << r.out;
    EXPECT_FALSE(has(r.out, "abi-mismatch")) << "rejected plugins are not listed as filters";
    EXPECT_TRUE(has(r.err, "warning: plugin '" + pluginFile("abi-mismatch") + "' rejected"))
        << r.err;
    EXPECT_TRUE(has(r.err, "ABI version " + std::to_string(kRbpfPluginAbiVersion +
                                                           RBPF_TEST_ABI_VERSION_OFFSET)))
        << r.err;
    EXPECT_TRUE(has(r.err, "expects ABI version " + std::to_string(kRbpfPluginAbiVersion)))
        << r.err;
    EXPECT_TRUE(has(r.err, pluginFile("sig-mismatch"))) << r.err;
    EXPECT_TRUE(has(r.err, pluginFile("no-entry"))) << r.err;
}

TEST(FiltersCommand, FindsPluginsThroughRbpfPluginPath) {
    const CliRun r = runRbpf("RBPF_PLUGIN_PATH=" + shellQuote(RBPF_TEST_PLUGIN_DIR), "filters");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_TRUE(has(r.out, "recorder  (" + pluginFile("recorder") + ")")) << r.out;
}

TEST(FiltersCommand, JsonListsFiltersParamsAndWarnings) {
    const CliRun r = runRbpf("RBPF_PLUGIN_PATH=",
                             "filters --json --plugin-path " + shellQuote(RBPF_TEST_PLUGIN_DIR));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    ASSERT_FALSE(r.out.empty());
    EXPECT_EQ(r.out.front(), '{') << r.out;
    EXPECT_TRUE(has(r.out, "\"recorder\"")) << r.out;
    EXPECT_TRUE(has(r.out, "\"fail_create\"")) << r.out;
    EXPECT_TRUE(has(r.out, "\"gain\"")) << r.out;
    EXPECT_TRUE(has(r.out, "\"warnings\"")) << r.out;
    EXPECT_TRUE(has(r.out, pluginFile("abi-mismatch"))) << r.out;
}

TEST(FiltersCommand, BadUsageExitsWithOne) {
    const CliRun missing = runRbpf("RBPF_PLUGIN_PATH=", "filters --plugin-path /nonexistent-rbpf");
    EXPECT_EQ(missing.exit_code, 1);
    EXPECT_TRUE(has(missing.err, "/nonexistent-rbpf")) << missing.err;
    const CliRun unknown = runRbpf("RBPF_PLUGIN_PATH=", "filters --frobnicate");
    EXPECT_EQ(unknown.exit_code, 1);
    EXPECT_TRUE(has(unknown.err, "--frobnicate")) << unknown.err;
}

}  // namespace
}  // namespace rbpf::plugin
