#include <rbpf/core/Errors.h>
#include <rbpf/plugin/PluginLoader.h>

#include <dlfcn.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <mutex>
#include <system_error>

namespace fs = std::filesystem;

namespace rbpf::plugin {

namespace {

constexpr const char* kPrefix = "rbpf-plugin-";
constexpr const char* kSuffix = ".so";

// Handles stay open for the process lifetime: engines created by a plugin may outlive the
// registry that loaded it, and unloading code that still has live objects would crash.
void keepForever(void* handle) {
    static std::mutex mutex;
    static std::vector<void*>* handles = new std::vector<void*>();
    const std::lock_guard<std::mutex> lock(mutex);
    handles->push_back(handle);
}

std::string canonicalOrSelf(const std::string& path) {
    std::error_code ec;
    const fs::path p = fs::weakly_canonical(fs::path(path), ec);
    return ec ? path : p.string();
}

std::vector<std::string> splitColons(const std::string& text) {
    std::vector<std::string> out;
    std::size_t start = 0;
    while (start <= text.size()) {
        const std::size_t end = std::min(text.find(':', start), text.size());
        if (end > start) out.push_back(text.substr(start, end - start));
        start = end + 1;
    }
    return out;
}

bool isFolder(const std::string& path) {
    std::error_code ec;
    return fs::is_directory(fs::path(path), ec);
}

}  // namespace

std::string coreBuildSignature() { return RBPF_PLUGIN_BUILD_SIGNATURE; }

bool PluginLoader::matchesPattern(const std::string& file_name) {
    return !filterNameOf(file_name).empty();
}

std::string PluginLoader::filterNameOf(const std::string& file_name) {
    const std::string prefix = kPrefix, suffix = kSuffix;
    if (file_name.find('/') != std::string::npos) return {};
    if (file_name.size() <= prefix.size() + suffix.size()) return {};
    if (file_name.compare(0, prefix.size(), prefix) != 0) return {};
    if (file_name.compare(file_name.size() - suffix.size(), suffix.size(), suffix) != 0) return {};
    return file_name.substr(prefix.size(), file_name.size() - prefix.size() - suffix.size());
}

std::string PluginLoader::defaultFolder() {
    std::error_code ec;
    const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
    if (ec || exe.empty()) return {};
    return (exe.parent_path().parent_path() / RBPF_PLUGIN_SUBDIR).lexically_normal().string();
}

std::vector<std::string> PluginLoader::folders(const PluginSearch& search) {
    std::vector<std::string> candidates;
    for (const auto& p : search.extra_paths) {
        if (!isFolder(p)) throw ConfigError("--plugin-path: '" + p + "' is not a folder");
        candidates.push_back(p);
    }
    if (search.use_env)
        if (const char* env = std::getenv("RBPF_PLUGIN_PATH"))
            for (const auto& p : splitColons(env))
                if (isFolder(p)) candidates.push_back(p);
    if (search.use_default) {
        const std::string d = defaultFolder();
        if (!d.empty() && isFolder(d)) candidates.push_back(d);
    }
    std::vector<std::string> out, canonical;
    for (const auto& c : candidates) {
        const std::string key = canonicalOrSelf(c);
        if (std::find(canonical.begin(), canonical.end(), key) != canonical.end()) continue;
        canonical.push_back(key);
        out.push_back(c);
    }
    return out;
}

void PluginLoader::load(const PluginSearch& search) {
    for (const auto& folder : folders(search)) {
        std::vector<std::string> files;
        std::error_code ec;
        for (fs::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec)) {
            const std::string name = it->path().filename().string();
            if (matchesPattern(name) &&
                (search.only_filter.empty() || filterNameOf(name) == search.only_filter))
                files.push_back(it->path().string());
        }
        if (ec) {
            diagnostics_.push_back(
                {folder, "", "plugin folder '" + folder + "' could not be read: " + ec.message()});
            continue;
        }
        std::sort(files.begin(), files.end());
        for (const auto& f : files) loadFile(f);
    }
}

void PluginLoader::reject(const std::string& file, const std::string& reason) {
    diagnostics_.push_back({file, filterNameOf(fs::path(file).filename().string()),
                            "plugin '" + file + "' rejected: " + reason});
}

void PluginLoader::loadFile(const std::string& path) {
    const std::string key = canonicalOrSelf(path);
    if (std::find(seen_.begin(), seen_.end(), key) != seen_.end()) return;
    seen_.push_back(key);

    // dlopen treats a name without '/' as a library to search for: force a path.
    const std::string open_path = path.find('/') == std::string::npos ? "./" + path : path;
    dlerror();
    void* handle = dlopen(open_path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!handle) {
        const char* why = dlerror();
        reject(path,
               std::string("not a loadable library: ") + (why ? why : "unknown dlopen error"));
        return;
    }
    keepForever(handle);

    dlerror();
    void* symbol = dlsym(handle, kEntryPointName);
    if (!symbol) {
        reject(path, std::string("no entry point '") + kEntryPointName +
                         "' (declare one with RBPF_DECLARE_PLUGIN)");
        return;
    }
    // POSIX guarantees object and function pointers convert through dlsym's void*.
    RbpfPluginEntryPoint entry = nullptr;
    static_assert(sizeof(entry) == sizeof(symbol));
    std::memcpy(&entry, &symbol, sizeof(entry));
    const RbpfPluginDescriptor* d = nullptr;
    try {
        d = entry();
    } catch (...) {
        reject(path, std::string("entry point '") + kEntryPointName + "' threw an exception");
        return;
    }
    if (!d) {
        reject(path, std::string("entry point '") + kEntryPointName + "' returned no descriptor");
        return;
    }
    // Only abi_version may be read before it is known to match: the rest may be laid out
    // differently in another ABI version.
    if (d->abi_version != kRbpfPluginAbiVersion) {
        reject(path, "plugin ABI version " + std::to_string(d->abi_version) +
                         ", but this rbpf-studio expects ABI version " +
                         std::to_string(kRbpfPluginAbiVersion) + "; rebuild the plugin");
        return;
    }
    const std::string core_signature = coreBuildSignature();
    const std::string signature = d->build_signature ? d->build_signature : "";
    if (signature != core_signature) {
        reject(path, "plugin built as '" + signature + "', but this rbpf-studio is '" +
                         core_signature + "'; rebuild the plugin against this rbpf-studio");
        return;
    }
    const std::string file_filter = filterNameOf(fs::path(path).filename().string());
    const std::string name = d->name ? d->name : "";
    if (name.empty() || !d->params || !d->create || !d->destroy) {
        reject(path, "incomplete descriptor (a name, params, create and destroy are required)");
        return;
    }
    if (!file_filter.empty() && name != file_filter) {
        reject(path, "declares filter '" + name + "' but its file name says '" + file_filter + "'");
        return;
    }
    LoadedPlugin plugin;
    plugin.file = path;
    plugin.descriptor = d;
    char error[1024] = {};
    bool listed = false;
    try {
        listed = d->params(&plugin.params, error, sizeof(error));
    } catch (...) {
        detail::copyMessage(error, sizeof(error), "an exception crossed the plugin boundary");
    }
    if (!listed) {
        reject(path, std::string("listing its parameters failed: ") + error);
        return;
    }
    plugins_.push_back(std::move(plugin));
}

}  // namespace rbpf::plugin
