#pragma once

// Every filter the application can run: the built-in ones compiled into rbpf_core and those
// from plugins, looked up by name. This is what `rbpf map --filter`, `rbpf filters` and the GUI
// use.

#include <rbpf/core/Params.h>
#include <rbpf/filter/Engine.h>
#include <rbpf/plugin/PluginLoader.h>

#include <functional>
#include <string>
#include <vector>

namespace rbpf::plugin {

/// What `rbpf filters` lists about one filter.
struct FilterInfo {
    std::string name;
    std::string description;
    std::string origin;  ///< the plugin file, or "built-in"
    std::vector<ParamSpec> params;
};

/// Makes an engine from a config whose params are complete and validated.
using EngineFactory = std::function<filter::EnginePtr(const filter::EngineConfig&)>;

/// Filters by name. Copyable and movable; engines it created stay valid after it is gone.
class FilterRegistry {
   public:
    /// An empty registry (no built-ins); add() fills it.
    FilterRegistry() = default;

    /// The built-in filters, then every plugin `search` finds (first name found wins; later
    /// duplicates become diagnostics). Throws ConfigError only for an extra path that is not a
    /// folder; bad plugin files become diagnostics().
    static FilterRegistry discover(const PluginSearch& search);
    /// Same, with the default folder and RBPF_PLUGIN_PATH after `extra_paths`.
    static FilterRegistry discover(const std::vector<std::string>& extra_paths = {});

    /// What a run of filter `name` needs: the built-in filters and the plugin file named for it
    /// (rbpf-plugin-<name>.so), so a run maps no other plugin's libraries. When that gives no
    /// filter `name`, every plugin, as discover() (an unknown name then lists every known one).
    static FilterRegistry discoverFor(const std::string& name,
                                      const std::vector<std::string>& extra_paths = {});

    /// Adds a filter; a name already present is not replaced: it becomes a diagnostic and
    /// false is returned.
    bool add(FilterInfo info, EngineFactory factory);
    /// Adds the plugins of `loader` (in its order) and its diagnostics.
    void addPlugins(const PluginLoader& loader);

    std::vector<FilterInfo> list() const;
    std::vector<std::string> names() const;
    bool contains(const std::string& name) const;
    /// Throws as create() does for an unknown or rejected name.
    const FilterInfo& info(const std::string& name) const;
    /// The parameter specs of `name` (throws as info()).
    const std::vector<ParamSpec>& filterParams(const std::string& name) const;
    /// Every parameter of `name` at its default.
    ParamSet defaultParams(const std::string& name) const;

    /// A new engine of filter `name`. `config.params` must hold exactly the filter's
    /// parameters (a ParamSet with no values means "all defaults"). Throws ConfigError naming
    /// the filter and listing the known ones when the name is unknown, RuntimeError naming the
    /// file and reason when that name's plugin file was rejected, ConfigError naming the key
    /// when the params do not match the filter's, and RuntimeError with the filter's own
    /// message when creation fails. The engine's deleter calls the plugin's destroy.
    filter::EnginePtr create(const std::string& name, const filter::EngineConfig& config) const;

    /// Plugin files skipped (with reasons) and duplicate names ignored, in discovery order.
    const std::vector<PluginDiagnostic>& diagnostics() const { return diagnostics_; }

   private:
    struct Entry {
        FilterInfo info;
        EngineFactory factory;
    };
    const Entry& entry(const std::string& name) const;
    std::vector<Entry> entries_;
    std::vector<PluginDiagnostic> diagnostics_;
};

}  // namespace rbpf::plugin
