// Fuzz targets for configuration: a YAML file as `rbpf map --config` and `rbpf live --config`
// read it, and `--set key=value` assignments (one per input line). Each either applies or is
// refused with a ConfigError naming the key (or an IoError for unreadable YAML); what is
// accepted resolves against the filter parameters, and the resolved configuration written as
// YAML reads back to the same values.
#include "Targets.h"

#include <rbpf/core/Errors.h>
#include <rbpf/filter/RbpfParams.h>
#include <rbpf/live/LiveConfig.h>
#include <rbpf/run/MapConfig.h>

#include <cstdio>
#include <string>

namespace rbpf::fuzz {

namespace {

/// Resolves `config` against the common filter parameters; when it resolves, its YAML form
/// must read back to the same parameters.
void resolveAndReread(const run::MapConfig& config) {
    const auto specs = filter::rbpfCommonParams();
    ParamSet resolved;
    try {
        resolved = config.resolveParams(specs);
        (void)filter::fromParamSet(resolved);
    } catch (const ConfigError&) {
        return;
    }
    run::MapConfig again;
    try {
        const std::string printed = config.toYaml(resolved);
        again.applyYamlFile(writeInputFile(printed.data(), printed.size(), "-again.yaml"));
    } catch (const std::exception& e) {
        std::fprintf(stderr, "%s\n", e.what());
        require(false, "a resolved configuration's YAML reads back");
    }
    require(again.resolveParams(specs).values() == resolved.values(),
            "a resolved configuration's YAML gives the same parameters");
}

}  // namespace

int yamlConfig(const std::uint8_t* data, std::size_t size) {
    const std::string path = writeInputFile(data, size, ".yaml");
    try {
        run::MapConfig config;
        config.filter = "basic";
        config.applyYamlFile(path);
        resolveAndReread(config);
    } catch (const ConfigError&) {
    } catch (const IoError&) {
    }
    try {
        live::LiveConfig live;
        live.applyYamlFile(path);
    } catch (const ConfigError&) {
    } catch (const IoError&) {
    }
    return 0;
}

int setAssignments(const std::uint8_t* data, std::size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    run::MapConfig config;
    std::size_t begin = 0;
    while (begin < text.size()) {
        std::size_t end = text.find('\n', begin);
        if (end == std::string::npos) end = text.size();
        try {
            config.applySet(text.substr(begin, end - begin));
        } catch (const ConfigError&) {
        }
        begin = end + 1;
    }
    resolveAndReread(config);
    return 0;
}

}  // namespace rbpf::fuzz
