#pragma once

// Helpers shared by the plugin tests: the test plugin folder and scratch folders.

#include <rbpf/plugin/PluginLoader.h>

#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <fstream>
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

/// A fresh empty folder under the system temp folder, removed with the object.
class ScratchDir {
   public:
    ScratchDir() {
        static std::atomic<int> counter{0};
        path_ =
            std::filesystem::temp_directory_path() /
            ("rbpf-plugin-test-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
        std::filesystem::remove_all(path_);
        std::filesystem::create_directories(path_);
    }
    ~ScratchDir() {
        std::error_code ec;
        std::filesystem::remove_all(path_, ec);
    }
    ScratchDir(const ScratchDir&) = delete;
    ScratchDir& operator=(const ScratchDir&) = delete;

    std::string str() const { return path_.string(); }
    std::string file(const std::string& name) const { return (path_ / name).string(); }
    void write(const std::string& name, const std::string& text) const {
        std::ofstream(path_ / name) << text;
    }
    void copyIn(const std::string& from, const std::string& name) const {
        std::filesystem::copy_file(from, path_ / name);
    }

   private:
    std::filesystem::path path_;
};

}  // namespace rbpf::plugin::test
