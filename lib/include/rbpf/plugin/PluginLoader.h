#pragma once

// Finds and opens filter plugins: only files named rbpf-plugin-*.so, only in known folders,
// and only those whose ABI version and build signature match the core's.

#include <rbpf/core/Params.h>
#include <rbpf/plugin/PluginApi.h>

#include <string>
#include <vector>

namespace rbpf::plugin {

/// Where to look, in priority order (the first plugin found with a name wins).
struct PluginSearch {
    std::vector<std::string> extra_paths;  ///< `--plugin-path` folders, first; each must exist
    bool use_env = true;      ///< then the colon-separated RBPF_PLUGIN_PATH (missing ones skipped)
    bool use_default = true;  ///< then <exe dir>/../lib/rbpf-studio/plugins (via /proc/self/exe)
    /// When set, only the files named for this filter (rbpf-plugin-<only_filter>.so) are loaded.
    std::string only_filter;
};

/// A plugin file that was skipped, with the reason; `rbpf filters` prints these as warnings.
struct PluginDiagnostic {
    std::string file;     ///< path of the plugin file
    std::string filter;   ///< the filter name the file would provide (<name> of its file name)
    std::string message;  ///< full sentence naming the file and the reason
};

/// A plugin that passed every check. `descriptor` points into the library, which stays loaded
/// for the rest of the process (engines it created may outlive any registry).
struct LoadedPlugin {
    std::string file;
    const RbpfPluginDescriptor* descriptor = nullptr;
    std::vector<ParamSpec> params;
};

/// Opens plugins with dlopen(RTLD_NOW | RTLD_LOCAL); never dlcloses. Bad files never throw:
/// they become diagnostics(). Not thread-safe (one loader per discovery).
class PluginLoader {
   public:
    /// True for "rbpf-plugin-<name>.so" with a non-empty name (a bare file name, no folder).
    static bool matchesPattern(const std::string& file_name);
    /// "<name>" of "rbpf-plugin-<name>.so"; empty when the name does not match.
    static std::string filterNameOf(const std::string& file_name);
    /// <exe dir>/../RBPF_PLUGIN_SUBDIR, or empty when /proc/self/exe cannot be read.
    static std::string defaultFolder();
    /// The folders `search` names, in order, duplicates (same canonical path) removed.
    /// Throws ConfigError naming `--plugin-path` when an extra path is not a folder.
    static std::vector<std::string> folders(const PluginSearch& search);

    /// Loads every matching file of every folder of `search` (files by name within a folder).
    void load(const PluginSearch& search);
    /// Checks and loads one file (any name); the result goes to plugins() or diagnostics().
    /// A file already loaded (same canonical path) is skipped silently.
    void loadFile(const std::string& path);

    const std::vector<LoadedPlugin>& plugins() const { return plugins_; }
    const std::vector<PluginDiagnostic>& diagnostics() const { return diagnostics_; }

   private:
    void reject(const std::string& file, const std::string& reason);
    std::vector<LoadedPlugin> plugins_;
    std::vector<PluginDiagnostic> diagnostics_;
    std::vector<std::string> seen_;  ///< canonical paths already handled
};

}  // namespace rbpf::plugin
