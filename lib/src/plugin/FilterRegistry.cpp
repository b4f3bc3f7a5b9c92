#include <rbpf/core/Errors.h>
#include <rbpf/plugin/FilterRegistry.h>

#include "BuiltInFilters.h"

#include <algorithm>

namespace rbpf::plugin {

namespace {

constexpr const char* kBuiltIn = "built-in";

// Index of the ParamValue alternative a spec type holds (bool, int64, double, string).
std::size_t valueIndexOf(ParamSpec::Type t) {
    switch (t) {
        case ParamSpec::Type::Bool:
            return 0;
        case ParamSpec::Type::Int:
            return 1;
        case ParamSpec::Type::Double:
            return 2;
        case ParamSpec::Type::String:
        case ParamSpec::Type::Enum:
            return 3;
    }
    return 3;
}

// The config handed to an engine: all defaults when `given` is empty, else `given` after
// checking it holds exactly the filter's parameters with the declared types.
filter::EngineConfig checkedConfig(const FilterInfo& info, const filter::EngineConfig& given) {
    if (given.params.values().empty()) {
        filter::EngineConfig c = given;
        c.params = ParamSet(info.params);
        return c;
    }
    const auto& values = given.params.values();
    for (const auto& spec : info.params) {
        const auto it = values.find(spec.name);
        if (it == values.end())
            throw ConfigError("filter '" + info.name + "': parameter 'filter.params." + spec.name +
                              "' is missing");
        if (it->second.index() != valueIndexOf(spec.type))
            throw ConfigError("filter '" + info.name + "': parameter 'filter.params." + spec.name +
                              "' has the wrong type");
    }
    for (const auto& entry : values) {
        const std::string& name = entry.first;
        const bool declared = std::any_of(info.params.begin(), info.params.end(),
                                          [&](const ParamSpec& s) { return s.name == name; });
        if (!declared)
            throw ConfigError("filter '" + info.name + "' has no parameter 'filter.params." + name +
                              "'");
    }
    return given;
}

EngineFactory pluginFactory(const LoadedPlugin& plugin) {
    const RbpfPluginDescriptor* d = plugin.descriptor;
    const std::string file = plugin.file;
    return [d, file](const filter::EngineConfig& config) {
        char error[1024] = {};
        filter::Engine* raw = nullptr;
        try {
            raw = d->create(&config, error, sizeof(error));
        } catch (...) {
            detail::copyMessage(error, sizeof(error), "an exception crossed the plugin boundary");
        }
        if (!raw)
            throw RuntimeError("filter '" + std::string(d->name) + "' (" + file +
                               ") could not be created: " + (error[0] ? error : "no reason given"));
        auto destroy = d->destroy;
        return filter::EnginePtr(raw, [destroy](filter::Engine* e) { destroy(e); });
    };
}

}  // namespace

FilterRegistry FilterRegistry::discover(const PluginSearch& search) {
    FilterRegistry registry;
    addBuiltInFilters(registry);
    PluginLoader loader;
    loader.load(search);
    registry.addPlugins(loader);
    return registry;
}

FilterRegistry FilterRegistry::discover(const std::vector<std::string>& extra_paths) {
    PluginSearch search;
    search.extra_paths = extra_paths;
    return discover(search);
}

FilterRegistry FilterRegistry::discoverFor(const std::string& name,
                                           const std::vector<std::string>& extra_paths) {
    PluginSearch search;
    search.extra_paths = extra_paths;
    search.only_filter = name;
    FilterRegistry registry = discover(search);
    if (registry.contains(name)) return registry;
    return discover(extra_paths);
}

bool FilterRegistry::add(FilterInfo info, EngineFactory factory) {
    if (contains(info.name)) {
        const std::string& first = entry(info.name).info.origin;
        diagnostics_.push_back({info.origin, info.name,
                                "filter '" + info.name + "' from '" + info.origin +
                                    "' ignored: already provided by '" + first + "'"});
        return false;
    }
    entries_.push_back({std::move(info), std::move(factory)});
    return true;
}

void FilterRegistry::addPlugins(const PluginLoader& loader) {
    // Keep discovery order: a rejected file and a duplicate report where they were found.
    for (const auto& d : loader.diagnostics()) diagnostics_.push_back(d);
    for (const auto& p : loader.plugins()) {
        FilterInfo info;
        info.name = p.descriptor->name;
        info.description = p.descriptor->description ? p.descriptor->description : "";
        info.origin = p.file;
        info.params = p.params;
        add(std::move(info), pluginFactory(p));
    }
}

std::vector<FilterInfo> FilterRegistry::list() const {
    std::vector<FilterInfo> out;
    for (const auto& e : entries_) out.push_back(e.info);
    return out;
}

std::vector<std::string> FilterRegistry::names() const {
    std::vector<std::string> out;
    for (const auto& e : entries_) out.push_back(e.info.name);
    return out;
}

bool FilterRegistry::contains(const std::string& name) const {
    return std::any_of(entries_.begin(), entries_.end(),
                       [&](const Entry& e) { return e.info.name == name; });
}

const FilterRegistry::Entry& FilterRegistry::entry(const std::string& name) const {
    for (const auto& e : entries_)
        if (e.info.name == name) return e;
    for (const auto& d : diagnostics_)
        if (d.filter == name && d.file != kBuiltIn)
            throw RuntimeError("filter '" + name + "' is not available: " + d.message);
    std::string known;
    for (const auto& e : entries_) known += (known.empty() ? "" : ", ") + e.info.name;
    throw ConfigError("unknown filter '" + name +
                      "' (known: " + (known.empty() ? std::string("none") : known) + ")");
}

const FilterInfo& FilterRegistry::info(const std::string& name) const { return entry(name).info; }

const std::vector<ParamSpec>& FilterRegistry::filterParams(const std::string& name) const {
    return entry(name).info.params;
}

ParamSet FilterRegistry::defaultParams(const std::string& name) const {
    return ParamSet(entry(name).info.params);
}

filter::EnginePtr FilterRegistry::create(const std::string& name,
                                         const filter::EngineConfig& config) const {
    const Entry& e = entry(name);
    const filter::EngineConfig checked = checkedConfig(e.info, config);
    filter::EnginePtr engine = e.factory(checked);
    if (!engine) throw RuntimeError("filter '" + name + "' returned no engine");
    return engine;
}

}  // namespace rbpf::plugin
