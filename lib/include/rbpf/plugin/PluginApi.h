#pragma once

// The contract between rbpf_core and a filter plugin (a MODULE named rbpf-plugin-<name>.so).
// A plugin exports exactly one C symbol, `rbpf_plugin_descriptor`, returning a pointer to a
// static RbpfPluginDescriptor; RBPF_DECLARE_PLUGIN writes it. The loader reads `abi_version`
// first (its offset never changes), then compares `build_signature` with the core's own, and
// only then calls the function pointers, which pass C++ types: that is safe only between
// builds with the same signature. Nothing throws across these functions.

#include <rbpf/core/Params.h>
#include <rbpf/filter/Engine.h>
#include <rbpf/plugin/Version.h>

#include <mrpt/version.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <exception>
#include <memory>
#include <string>
#include <type_traits>
#include <vector>

#define RBPF_PLUGIN_STR_(x) #x
#define RBPF_PLUGIN_STR(x) RBPF_PLUGIN_STR_(x)

#if defined(__clang__)
#define RBPF_PLUGIN_COMPILER "clang " __clang_version__
#elif defined(__GNUC__)
#define RBPF_PLUGIN_COMPILER "gcc " __VERSION__
#else
#define RBPF_PLUGIN_COMPILER "unknown-compiler"
#endif

#if defined(_LIBCPP_VERSION)
#define RBPF_PLUGIN_STDLIB "libc++ " RBPF_PLUGIN_STR(_LIBCPP_VERSION)
#elif defined(__GLIBCXX__)
#define RBPF_PLUGIN_STDLIB \
    "libstdc++ " RBPF_PLUGIN_STR(__GLIBCXX__) " cxx11abi=" RBPF_PLUGIN_STR(_GLIBCXX_USE_CXX11_ABI)
#else
#define RBPF_PLUGIN_STDLIB "unknown-stdlib"
#endif

#if defined(_GLIBCXX_DEBUG) || defined(_LIBCPP_DEBUG)
#define RBPF_PLUGIN_STDLIB_MODE " debug"
#else
#define RBPF_PLUGIN_STDLIB_MODE ""
#endif

/// What a plugin must share with the core to exchange C++ objects: project version, compiler,
/// standard library (and its ABI switches) and MRPT version. Expanded in the plugin's own
/// translation unit, so it records the plugin's build; the core compares it with its own.
#define RBPF_PLUGIN_BUILD_SIGNATURE                              \
    "rbpf-studio " RBPF_STUDIO_VERSION "; " RBPF_PLUGIN_COMPILER \
    "; " RBPF_PLUGIN_STDLIB RBPF_PLUGIN_STDLIB_MODE "; mrpt " RBPF_PLUGIN_STR(MRPT_VERSION)

#if defined(__GNUC__)
#define RBPF_PLUGIN_EXPORT __attribute__((visibility("default")))
#else
#define RBPF_PLUGIN_EXPORT
#endif

/// Bumped whenever RbpfPluginDescriptor or a type passed through it changes layout.
/// 2: filter::StepStats carries a filter's own figures as named diagnostics; its GA fields
///    (ga_round, class sizes, crossovers, mutations, MH counts, alpha and match-quality means)
///    are gone. A version-1 plugin is refused with a message naming both versions.
/// 3: filter::Engine saves and restores its whole state for session files (canWriteState,
///    writeState, readState), and map::TiledGrid's tiles carry their occupied bits.
/// 4: map::TiledGrid carries a content id and filter::LikelihoodField an id (the likelihood's
///    per-thread cache of distances), so both changed size.
/// 5: io::Step carries the scan's sensor label and its MRPT observation as serialized bytes, and
///    filter::Snapshot's map is a map::GridCells, not MRPT's grid.
inline constexpr std::uint32_t kRbpfPluginAbiVersion = 5;

extern "C" {

/// Static data of one plugin; every pointer stays valid while the library is loaded (the loader
/// never unloads it). `abi_version` must stay the first member in every future version.
struct RbpfPluginDescriptor {
    std::uint32_t abi_version;    ///< kRbpfPluginAbiVersion of the plugin's build
    const char* name;             ///< filter name, equal to <name> in rbpf-plugin-<name>.so
    const char* description;      ///< one line
    const char* build_signature;  ///< RBPF_PLUGIN_BUILD_SIGNATURE of the plugin's build
    /// Fills `*out` with the parameter specs. On failure returns false and writes a
    /// NUL-terminated message of at most `error_size` bytes into `error`.
    bool (*params)(std::vector<rbpf::ParamSpec>* out, char* error, std::size_t error_size);
    /// A new engine owned by the caller, to be released with `destroy`; nullptr and a message
    /// in `error` on failure. `config->params` is complete and validated against `params`.
    rbpf::filter::Engine* (*create)(const rbpf::filter::EngineConfig* config, char* error,
                                    std::size_t error_size);
    /// Destroys an engine returned by this plugin's `create` (nullptr is ignored).
    void (*destroy)(rbpf::filter::Engine* engine);
};

/// The one entry point a plugin exports (type of `rbpf_plugin_descriptor`).
typedef const RbpfPluginDescriptor* (*RbpfPluginEntryPoint)();

}  // extern "C"

namespace rbpf::plugin {

/// The symbol the loader looks up.
inline constexpr const char* kEntryPointName = "rbpf_plugin_descriptor";

/// RBPF_PLUGIN_BUILD_SIGNATURE as compiled into rbpf_core.
std::string coreBuildSignature();

namespace detail {

/// Copies `message` into `buffer` (truncated, always NUL-terminated when `size` > 0).
inline void copyMessage(char* buffer, std::size_t size, const char* message) noexcept {
    if (!buffer || size == 0) return;
    const std::size_t n = std::min(std::strlen(message), size - 1);
    std::memcpy(buffer, message, n);
    buffer[n] = '\0';
}

/// The C-compatible wrappers RBPF_DECLARE_PLUGIN puts around a plugin's two C++ functions:
/// `ParamsFn()` -> std::vector<ParamSpec>, `CreateFn(const EngineConfig&)` -> a unique_ptr to
/// an Engine (or a type derived from it). Every exception is caught and turned into a message.
template <auto ParamsFn, auto CreateFn>
struct PluginExports {
    static bool params(std::vector<ParamSpec>* out, char* error, std::size_t error_size) {
        try {
            *out = ParamsFn();
            return true;
        } catch (const std::exception& e) {
            copyMessage(error, error_size, e.what());
        } catch (...) {
            copyMessage(error, error_size, "unknown exception while listing parameters");
        }
        return false;
    }

    static filter::Engine* create(const filter::EngineConfig* config, char* error,
                                  std::size_t error_size) {
        using Made = decltype(CreateFn(*config));
        static_assert(std::is_same_v<typename Made::deleter_type,
                                     std::default_delete<typename Made::element_type>>,
                      "CREATE_FN must return a std::unique_ptr with the default deleter: "
                      "destroy() deletes the engine inside the plugin");
        try {
            auto engine = CreateFn(*config);
            if (!engine) copyMessage(error, error_size, "the plugin's factory returned no engine");
            return engine.release();
        } catch (const std::exception& e) {
            copyMessage(error, error_size, e.what());
        } catch (...) {
            copyMessage(error, error_size, "unknown exception while creating the engine");
        }
        return nullptr;
    }

    static void destroy(filter::Engine* engine) {
        try {
            delete engine;
        } catch (...) {
            // A throwing destructor must not cross the C boundary; nothing else can be done.
        }
    }
};

}  // namespace detail
}  // namespace rbpf::plugin

/// Exports a plugin in one line, at namespace scope of exactly one .cpp of the MODULE:
///   RBPF_DECLARE_PLUGIN("annealed-ga", "Annealed mixture proposal ...", myParams, makeMyEngine)
/// `PARAMS_FN`: std::vector<rbpf::ParamSpec>(); `CREATE_FN`: std::unique_ptr<Derived>(const
/// rbpf::filter::EngineConfig&) with Derived an rbpf::filter::Engine.
#define RBPF_DECLARE_PLUGIN(NAME, DESCRIPTION, PARAMS_FN, CREATE_FN)                              \
    extern "C" RBPF_PLUGIN_EXPORT const RbpfPluginDescriptor* rbpf_plugin_descriptor() {          \
        using RbpfPluginExports_ = ::rbpf::plugin::detail::PluginExports<&PARAMS_FN, &CREATE_FN>; \
        static const RbpfPluginDescriptor descriptor{kRbpfPluginAbiVersion,                       \
                                                     NAME,                                        \
                                                     DESCRIPTION,                                 \
                                                     RBPF_PLUGIN_BUILD_SIGNATURE,                 \
                                                     &RbpfPluginExports_::params,                 \
                                                     &RbpfPluginExports_::create,                 \
                                                     &RbpfPluginExports_::destroy};               \
        return &descriptor;                                                                       \
    }
