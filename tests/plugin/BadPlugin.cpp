// Deliberately broken test plugins, one per compile definition:
//   RBPF_TEST_BAD_ABI        descriptor with another ABI version number
//   RBPF_TEST_BAD_SIGNATURE  right ABI version, foreign build signature
//   RBPF_TEST_NO_ENTRY       no entry point at all
// The descriptor is written by hand (not RBPF_DECLARE_PLUGIN) to fake another build.

#include <rbpf/plugin/PluginApi.h>

#if defined(RBPF_TEST_BAD_ABI)
inline constexpr std::uint32_t kDeclaredAbi = kRbpfPluginAbiVersion + 41;
inline constexpr const char* kDeclaredSignature = RBPF_PLUGIN_BUILD_SIGNATURE;
#elif defined(RBPF_TEST_BAD_SIGNATURE)
inline constexpr std::uint32_t kDeclaredAbi = kRbpfPluginAbiVersion;
inline constexpr const char* kDeclaredSignature = "rbpf-studio 0.0.0; other-compiler; mrpt 0x100";
#endif

#if defined(RBPF_TEST_BAD_ABI) || defined(RBPF_TEST_BAD_SIGNATURE)
namespace {

bool noParams(std::vector<rbpf::ParamSpec>* out, char*, std::size_t) {
    out->clear();
    return true;
}
rbpf::filter::Engine* noEngine(const rbpf::filter::EngineConfig*, char* error, std::size_t n) {
    rbpf::plugin::detail::copyMessage(error, n, "must never be called");
    return nullptr;
}
void noDestroy(rbpf::filter::Engine*) {}

}  // namespace

extern "C" RBPF_PLUGIN_EXPORT const RbpfPluginDescriptor* rbpf_plugin_descriptor() {
    static const RbpfPluginDescriptor d{kDeclaredAbi,       "bad",     "broken on purpose",
                                        kDeclaredSignature, &noParams, &noEngine,
                                        &noDestroy};
    return &d;
}
#else
extern "C" RBPF_PLUGIN_EXPORT int rbpf_test_not_an_entry_point() { return 0; }
#endif
