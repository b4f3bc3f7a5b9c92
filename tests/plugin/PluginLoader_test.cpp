#include "TempDir.h"
#include "TestPlugins.h"

#include <rbpf/core/Errors.h>
#include <rbpf/plugin/PluginLoader.h>

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

namespace rbpf::plugin {
namespace {

using test::pluginFile;
using test::testFolderOnly;

const PluginDiagnostic* diagnosticFor(const PluginLoader& loader, const std::string& file) {
    for (const auto& d : loader.diagnostics())
        if (d.file == file) return &d;
    return nullptr;
}

const LoadedPlugin* pluginNamed(const PluginLoader& loader, const std::string& name) {
    for (const auto& p : loader.plugins())
        if (p.descriptor->name == name) return &p;
    return nullptr;
}

TEST(PluginLoader, MatchesOnlyThePluginFilePattern) {
    EXPECT_TRUE(PluginLoader::matchesPattern("rbpf-plugin-annealed-ga.so"));
    EXPECT_EQ(PluginLoader::filterNameOf("rbpf-plugin-annealed-ga.so"), "annealed-ga");
    EXPECT_FALSE(PluginLoader::matchesPattern("rbpf-plugin-.so"));
    EXPECT_FALSE(PluginLoader::matchesPattern("librbpf-plugin-x.so"));
    EXPECT_FALSE(PluginLoader::matchesPattern("rbpf-plugin-x.so.1"));
    EXPECT_FALSE(PluginLoader::matchesPattern("rbpf-plugin-x.dll"));
    EXPECT_FALSE(PluginLoader::matchesPattern("dir/rbpf-plugin-x.so"));
}

TEST(PluginLoader, LoadsTheGoodPluginWithItsParams) {
    PluginLoader loader;
    loader.load(testFolderOnly());
    ASSERT_EQ(loader.plugins().size(), 1u) << "only the recorder test plugin is valid";
    const LoadedPlugin& p = loader.plugins().front();
    EXPECT_EQ(p.file, pluginFile("recorder"));
    EXPECT_STREQ(p.descriptor->name, "recorder");
    EXPECT_EQ(p.descriptor->abi_version, kRbpfPluginAbiVersion);
    EXPECT_EQ(std::string(p.descriptor->build_signature), coreBuildSignature());
    ASSERT_EQ(p.params.size(), 2u);
    EXPECT_EQ(p.params[0].name, "gain");
    EXPECT_EQ(p.params[1].name, "fail_create");
}

TEST(PluginLoader, BuildSignatureNamesVersionCompilerStdlibAndMrpt) {
    const std::string s = coreBuildSignature();
    EXPECT_NE(s.find("rbpf-studio " RBPF_STUDIO_VERSION), std::string::npos) << s;
    EXPECT_NE(s.find("mrpt 0x"), std::string::npos) << s;
    EXPECT_NE(s.find("libstdc++"), std::string::npos) << s;
}

TEST(PluginLoader, RejectsAbiMismatchNamingFileAndBothVersions) {
    PluginLoader loader;
    loader.load(testFolderOnly());
    const std::string file = pluginFile("abi-mismatch");
    const PluginDiagnostic* d = diagnosticFor(loader, file);
    ASSERT_NE(d, nullptr);
    EXPECT_EQ(d->filter, "abi-mismatch");
    const std::string theirs =
        "ABI version " + std::to_string(kRbpfPluginAbiVersion + RBPF_TEST_ABI_VERSION_OFFSET);
    const std::string ours = "expects ABI version " + std::to_string(kRbpfPluginAbiVersion);
    EXPECT_NE(d->message.find(file), std::string::npos) << d->message;
    EXPECT_NE(d->message.find(theirs), std::string::npos) << d->message;
    EXPECT_NE(d->message.find(ours), std::string::npos) << d->message;
    EXPECT_EQ(pluginNamed(loader, "bad"), nullptr);
}

TEST(PluginLoader, RejectsForeignBuildSignatureNamingBoth) {
    PluginLoader loader;
    loader.load(testFolderOnly());
    const PluginDiagnostic* d = diagnosticFor(loader, pluginFile("sig-mismatch"));
    ASSERT_NE(d, nullptr);
    EXPECT_NE(d->message.find("rbpf-studio 0.0.0; other-compiler"), std::string::npos)
        << d->message;
    EXPECT_NE(d->message.find(coreBuildSignature()), std::string::npos) << d->message;
}

TEST(PluginLoader, RejectsLibraryWithoutEntryPoint) {
    PluginLoader loader;
    loader.load(testFolderOnly());
    const PluginDiagnostic* d = diagnosticFor(loader, pluginFile("no-entry"));
    ASSERT_NE(d, nullptr);
    EXPECT_NE(d->message.find("rbpf_plugin_descriptor"), std::string::npos) << d->message;
    EXPECT_EQ(loader.diagnostics().size(), 3u) << "abi-mismatch, sig-mismatch, no-entry";
}

TEST(PluginLoader, RejectsNonLibraryWithMessage) {
    const rbpf::test::TempDir dir;
    dir.write("rbpf-plugin-x.so", "this is not an ELF file\n");
    PluginLoader loader;
    PluginSearch s;
    s.extra_paths = {dir.path()};
    s.use_env = s.use_default = false;
    loader.load(s);
    EXPECT_TRUE(loader.plugins().empty());
    ASSERT_EQ(loader.diagnostics().size(), 1u);
    const PluginDiagnostic& d = loader.diagnostics().front();
    EXPECT_EQ(d.file, dir.file("rbpf-plugin-x.so"));
    EXPECT_EQ(d.filter, "x");
    EXPECT_NE(d.message.find(dir.file("rbpf-plugin-x.so")), std::string::npos) << d.message;
    EXPECT_NE(d.message.find("not a loadable library"), std::string::npos) << d.message;
}

TEST(PluginLoader, IgnoresFilesNotMatchingThePattern) {
    const rbpf::test::TempDir dir;
    for (const char* name : {"recorder.so", "librbpf-plugin-recorder.so",
                             "rbpf-plugin-recorder.so.bak", "rbpf-plugin-recorder.txt"})
        std::filesystem::copy_file(pluginFile("recorder"), dir.file(name));
    dir.write("README", "not a plugin");
    PluginLoader loader;
    PluginSearch s;
    s.extra_paths = {dir.path()};
    s.use_env = s.use_default = false;
    loader.load(s);
    EXPECT_TRUE(loader.plugins().empty());
    EXPECT_TRUE(loader.diagnostics().empty());
}

TEST(PluginLoader, LoadsFromRbpfPluginPathSkippingMissingEntries) {
    const std::string value = "/nonexistent-rbpf-folder::" + std::string(RBPF_TEST_PLUGIN_DIR);
    ASSERT_EQ(::setenv("RBPF_PLUGIN_PATH", value.c_str(), 1), 0);
    PluginSearch s;
    s.use_default = false;
    const auto folders = PluginLoader::folders(s);
    PluginLoader loader;
    loader.load(s);
    ::unsetenv("RBPF_PLUGIN_PATH");
    ASSERT_EQ(folders.size(), 1u);
    EXPECT_EQ(folders.front(), RBPF_TEST_PLUGIN_DIR);
    EXPECT_NE(pluginNamed(loader, "recorder"), nullptr);
}

TEST(PluginLoader, EnvIsIgnoredWhenDisabled) {
    ASSERT_EQ(::setenv("RBPF_PLUGIN_PATH", RBPF_TEST_PLUGIN_DIR, 1), 0);
    PluginSearch s;
    s.use_env = false;
    s.use_default = false;
    const auto folders = PluginLoader::folders(s);
    ::unsetenv("RBPF_PLUGIN_PATH");
    EXPECT_TRUE(folders.empty());
}

TEST(PluginLoader, MissingPluginPathIsConfigErrorNamingIt) {
    PluginSearch s;
    s.extra_paths = {"/nonexistent-rbpf-folder"};
    try {
        PluginLoader::folders(s);
        FAIL() << "expected ConfigError";
    } catch (const ConfigError& e) {
        EXPECT_NE(std::string(e.what()).find("--plugin-path"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("/nonexistent-rbpf-folder"), std::string::npos);
    }
}

TEST(PluginLoader, SameFolderTwiceLoadsEachFileOnce) {
    PluginSearch s = testFolderOnly();
    s.extra_paths.push_back(std::string(RBPF_TEST_PLUGIN_DIR) + "/.");
    EXPECT_EQ(PluginLoader::folders(s).size(), 1u);
    PluginLoader loader;
    loader.load(s);
    loader.loadFile(pluginFile("recorder"));
    EXPECT_EQ(loader.plugins().size(), 1u);
    EXPECT_EQ(loader.diagnostics().size(), 3u);
}

TEST(PluginLoader, DefaultFolderIsNextToTheExecutablesPrefix) {
    // Test executables live in the build's bin folder, like `rbpf`.
    namespace fs = std::filesystem;
    EXPECT_EQ(fs::weakly_canonical(PluginLoader::defaultFolder()),
              fs::weakly_canonical(RBPF_PLUGIN_DIR));
}

}  // namespace
}  // namespace rbpf::plugin
