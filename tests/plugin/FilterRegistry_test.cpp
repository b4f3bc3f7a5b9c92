#include "TempDir.h"
#include "TestPlugins.h"

#include <rbpf/core/Errors.h>
#include <rbpf/plugin/FilterRegistry.h>

#include <dlfcn.h>
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>

namespace rbpf::plugin {
namespace {

using test::pluginFile;
using test::testFolderOnly;

// The recorder plugin's own count of engines alive, read through its extra C symbol.
int liveRecorderEngines() {
    void* handle = dlopen(pluginFile("recorder").c_str(), RTLD_NOW | RTLD_NOLOAD);
    if (!handle) return -1;
    void* symbol = dlsym(handle, "rbpf_test_recorder_live_engines");
    dlclose(handle);  // drops only the reference NOLOAD added
    if (!symbol) return -2;
    int (*fn)() = nullptr;
    std::memcpy(&fn, &symbol, sizeof(fn));
    return fn();
}

io::Step stepAt(std::size_t index, double t, double x) {
    io::Step s;
    s.index = index;
    s.timestamp = t;
    s.odometry = {x, 0.0, 0.0};
    s.has_odometry = true;
    return s;
}

const FilterInfo* infoNamed(const std::vector<FilterInfo>& list, const std::string& name) {
    for (const auto& f : list)
        if (f.name == name) return &f;
    return nullptr;
}

TEST(FilterRegistry, ListsPluginWithItsParamsAndDefaults) {
    const auto registry = FilterRegistry::discover(testFolderOnly());
    const auto list = registry.list();
    const FilterInfo* f = infoNamed(list, "recorder");
    ASSERT_NE(f, nullptr);
    EXPECT_EQ(f->origin, pluginFile("recorder"));
    EXPECT_EQ(f->description, "Records the steps it sees (test plugin)");
    ASSERT_EQ(f->params.size(), 2u);
    EXPECT_EQ(f->params[0].name, "gain");
    EXPECT_EQ(f->params[0].type, ParamSpec::Type::Double);
    EXPECT_DOUBLE_EQ(std::get<double>(f->params[0].default_value), 0.5);
    EXPECT_DOUBLE_EQ(f->params[0].min, 0.0);
    EXPECT_DOUBLE_EQ(f->params[0].max, 1.0);
    EXPECT_EQ(f->params[1].name, "fail_create");
    EXPECT_EQ(f->params[1].type, ParamSpec::Type::Bool);

    const ParamSet defaults = registry.defaultParams("recorder");
    EXPECT_DOUBLE_EQ(defaults.getDouble("gain"), 0.5);
    EXPECT_FALSE(defaults.getBool("fail_create"));
    EXPECT_EQ(registry.filterParams("recorder").size(), 2u);
}

TEST(FilterRegistry, CreateAndDestroyGoThroughThePlugin) {
    const auto registry = FilterRegistry::discover(testFolderOnly());
    const int before = liveRecorderEngines();
    ASSERT_GE(before, 0);
    {
        filter::EngineConfig config;
        config.params = registry.defaultParams("recorder");
        auto engine = registry.create("recorder", config);
        ASSERT_TRUE(engine);
        EXPECT_EQ(liveRecorderEngines(), before + 1);
        auto second = registry.create("recorder", config);
        EXPECT_EQ(liveRecorderEngines(), before + 2);
    }
    EXPECT_EQ(liveRecorderEngines(), before);
}

TEST(FilterRegistry, CreatesWithTheGivenParams) {
    const auto registry = FilterRegistry::discover(testFolderOnly());
    filter::EngineConfig config;
    config.particles = 7;
    config.seed = 3;
    config.params = registry.defaultParams("recorder");
    config.params.setFromText("gain", "0.25", "filter.params.gain");
    auto engine = registry.create("recorder", config);
    const auto s0 = engine->process(stepAt(0, 10.0, 1.0));
    const auto s1 = engine->process(stepAt(1, 10.5, 2.0));
    EXPECT_DOUBLE_EQ(s0.diagnostic("gain"), 0.25);  // a plugin's own figure, by name
    EXPECT_TRUE(std::isnan(s0.diagnostic("alpha_mean")));
    EXPECT_EQ(s1.particles, 7u);
    EXPECT_EQ(s1.index, 1u);
    EXPECT_DOUBLE_EQ(s1.best_pose.x, 2.0);
    const auto snap = engine->snapshot();
    ASSERT_TRUE(snap);
    EXPECT_EQ(snap->step, 2u);
    ASSERT_EQ(snap->odometry.size(), 2u);
    EXPECT_DOUBLE_EQ(snap->odometry[1].t, 10.5);
}

TEST(FilterRegistry, EmptyParamsMeanDefaults) {
    const auto registry = FilterRegistry::discover(testFolderOnly());
    auto engine = registry.create("recorder", filter::EngineConfig{});
    EXPECT_DOUBLE_EQ(engine->process(stepAt(0, 1.0, 0.0)).diagnostic("gain"), 0.5);
}

TEST(FilterRegistry, ParamsOfAnotherFilterAreConfigErrorNamingTheKey) {
    const auto registry = FilterRegistry::discover(testFolderOnly());
    ParamSpec other;
    other.name = "alpha";
    other.default_value = 0.1;
    filter::EngineConfig config;
    config.params = ParamSet({other});
    try {
        registry.create("recorder", config);
        FAIL() << "expected ConfigError";
    } catch (const ConfigError& e) {
        EXPECT_NE(std::string(e.what()).find("filter.params.gain"), std::string::npos) << e.what();
    }
}

TEST(FilterRegistry, CreateFailureIsRuntimeErrorWithThePluginsMessage) {
    const auto registry = FilterRegistry::discover(testFolderOnly());
    filter::EngineConfig config;
    config.params = registry.defaultParams("recorder");
    config.params.setFromText("fail_create", "true", "filter.params.fail_create");
    const int before = liveRecorderEngines();
    try {
        registry.create("recorder", config);
        FAIL() << "expected RuntimeError";
    } catch (const RuntimeError& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("recorder asked to fail"), std::string::npos) << what;
        EXPECT_NE(what.find(pluginFile("recorder")), std::string::npos) << what;
    }
    EXPECT_EQ(liveRecorderEngines(), before);
}

TEST(FilterRegistry, UnknownNameIsConfigErrorListingKnownNames) {
    const auto registry = FilterRegistry::discover(testFolderOnly());
    try {
        registry.create("no-such-filter", filter::EngineConfig{});
        FAIL() << "expected ConfigError";
    } catch (const ConfigError& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("no-such-filter"), std::string::npos) << what;
        for (const auto& name : registry.names())
            EXPECT_NE(what.find(name), std::string::npos) << name << " missing from: " << what;
        EXPECT_NE(what.find("recorder"), std::string::npos) << what;
    }
    EXPECT_THROW(registry.defaultParams("no-such-filter"), ConfigError);
}

TEST(FilterRegistry, RejectedPluginByNameIsRuntimeErrorNamingFileAndReason) {
    const auto registry = FilterRegistry::discover(testFolderOnly());
    EXPECT_FALSE(registry.contains("abi-mismatch"));
    try {
        registry.create("abi-mismatch", filter::EngineConfig{});
        FAIL() << "expected RuntimeError";
    } catch (const RuntimeError& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find(pluginFile("abi-mismatch")), std::string::npos) << what;
        EXPECT_NE(what.find("ABI version"), std::string::npos) << what;
    }
}

TEST(FilterRegistry, DuplicateNameFirstFoundWinsAndTheOtherIsReported) {
    const rbpf::test::TempDir dir;
    std::filesystem::copy_file(pluginFile("recorder"), dir.file("rbpf-plugin-recorder.so"));
    PluginSearch s = testFolderOnly();
    s.extra_paths.insert(s.extra_paths.begin(), dir.path());
    const auto registry = FilterRegistry::discover(s);
    EXPECT_EQ(registry.info("recorder").origin, dir.file("rbpf-plugin-recorder.so"));
    bool reported = false;
    for (const auto& d : registry.diagnostics())
        if (d.file == pluginFile("recorder")) {
            reported = true;
            EXPECT_NE(d.message.find("already provided by"), std::string::npos) << d.message;
            EXPECT_NE(d.message.find(dir.file("rbpf-plugin-recorder.so")), std::string::npos);
        }
    EXPECT_TRUE(reported);
}

TEST(FilterRegistry, EnginesOutliveTheRegistry) {
    filter::EnginePtr engine;
    {
        const auto registry = FilterRegistry::discover(testFolderOnly());
        engine = registry.create("recorder", filter::EngineConfig{});
    }
    EXPECT_EQ(engine->process(stepAt(4, 2.0, 0.0)).index, 4u);
    engine.reset();
}

TEST(FilterRegistry, AddedBuiltInIsListedAsBuiltIn) {
    FilterRegistry registry;
    FilterInfo info;
    info.name = "fake";
    info.origin = "built-in";
    EXPECT_TRUE(
        registry.add(info, [](const filter::EngineConfig&) { return filter::EnginePtr(); }));
    EXPECT_FALSE(registry.add(info, nullptr));
    EXPECT_EQ(registry.names(), std::vector<std::string>{"fake"});
    ASSERT_EQ(registry.diagnostics().size(), 1u);
    EXPECT_THROW(registry.create("fake", filter::EngineConfig{}), RuntimeError)
        << "a factory returning no engine is a runtime failure";
}

TEST(FilterRegistry, BasicIsBuiltInAndComesFirst) {
    const auto registry = FilterRegistry::discover(testFolderOnly());
    const auto names = registry.names();
    ASSERT_FALSE(names.empty());
    EXPECT_EQ(names.front(), "basic");
    EXPECT_EQ(registry.info("basic").origin, "built-in");
    EXPECT_EQ(registry.defaultParams("basic").values().size(),
              registry.filterParams("basic").size());
    auto engine = registry.create("basic", filter::EngineConfig{});
    ASSERT_TRUE(engine);
}

TEST(FilterRegistry, PluginFileNamedLikeABuiltInCannotReplaceIt) {
    // A file whose name does not match its declared filter is rejected outright.
    const rbpf::test::TempDir dir;
    std::filesystem::copy_file(pluginFile("recorder"), dir.file("rbpf-plugin-basic.so"));
    PluginSearch s;
    s.extra_paths = {dir.path()};
    s.use_env = s.use_default = false;
    auto registry = FilterRegistry::discover(s);
    EXPECT_EQ(registry.info("basic").origin, "built-in");
    EXPECT_FALSE(registry.contains("recorder"));
    ASSERT_EQ(registry.diagnostics().size(), 1u);
    const std::string& message = registry.diagnostics().front().message;
    EXPECT_NE(message.find(dir.file("rbpf-plugin-basic.so")), std::string::npos) << message;
    EXPECT_NE(message.find("declares filter 'recorder'"), std::string::npos) << message;

    // A later filter with a built-in's name is ignored and reported.
    FilterInfo impostor;
    impostor.name = "basic";
    impostor.origin = "/somewhere/rbpf-plugin-basic.so";
    EXPECT_FALSE(registry.add(impostor, nullptr));
    EXPECT_EQ(registry.info("basic").origin, "built-in");
    EXPECT_NE(registry.diagnostics().back().message.find("already provided by 'built-in'"),
              std::string::npos)
        << registry.diagnostics().back().message;
}

}  // namespace
}  // namespace rbpf::plugin
