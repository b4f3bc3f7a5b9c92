#include <rbpf/core/Errors.h>
#include <rbpf/core/SiblingLibrary.h>

#include <dlfcn.h>

namespace rbpf {

namespace {

// The folder of the file holding this function (rbpf-core), found by its address rather than
// by name through the caller's run path (a sanitizer's dlopen interceptor is the caller then).
std::string coreFolder() {
    Dl_info core{};
    if (dladdr(reinterpret_cast<void*>(&siblingLibrarySymbol), &core) && core.dli_fname) {
        const std::string path = core.dli_fname;
        const std::size_t slash = path.rfind('/');
        if (slash != std::string::npos) return path.substr(0, slash + 1);
    }
    return std::string();
}

}  // namespace

void* siblingLibrarySymbol(const std::string& file_name, const char* symbol,
                           const std::string& purpose) {
    const std::string path = coreFolder() + file_name;
    void* lib = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!lib) {
        const char* why = dlerror();
        throw RuntimeError(purpose + ": cannot load " + path + ": " +
                           (why ? why : "unknown dlopen error"));
    }
    void* sym = dlsym(lib, symbol);
    if (!sym) throw RuntimeError(purpose + ": " + path + " has no " + symbol);
    return sym;
}

}  // namespace rbpf
