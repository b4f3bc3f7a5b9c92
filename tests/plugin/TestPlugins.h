#pragma once

// Helpers shared by the plugin tests: the folder of the test plugins, and a search of it alone.

#include <rbpf/plugin/PluginLoader.h>

#include <string>

namespace rbpf::plugin::test {

inline std::string pluginFile(const std::string& name) {
    return std::string(RBPF_TEST_PLUGIN_DIR) + "/rbpf-plugin-" + name + ".so";
}

/// A search of the test plugin folder only (no RBPF_PLUGIN_PATH, no installed folder).
inline PluginSearch testFolderOnly() {
    PluginSearch s;
    s.extra_paths = {RBPF_TEST_PLUGIN_DIR};
    s.use_env = false;
    s.use_default = false;
    return s;
}

}  // namespace rbpf::plugin::test
