// The libFuzzer entry point of one target (RBPF_FUZZ_ENTRY, set per executable).
#include "targets/Targets.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    return RBPF_FUZZ_ENTRY(data, size);
}

// The bounded operator new (lib/src/core/BoundedAllocation.cpp) allocates with malloc, which
// AddressSanitizer's operator delete would report as a mismatch.
extern "C" const char* __asan_default_options() { return "alloc_dealloc_mismatch=0"; }

// libfyaml 0.7.12 leaks its scanner's buffer when a document fails to build on some inputs
// (twenty single quotes are one; tests/fuzz/regressions/yaml-config/libfyaml-leak-quotes): a
// few kilobytes per rejected config file, inside the library. docs/RELIABILITY.md.
extern "C" const char* __lsan_default_suppressions() { return "leak:libfyaml.so\n"; }
