#include "RawlogSource.h"

#include <rbpf/io/RawlogEntry.h>

#include <type_traits>

extern "C" rbpf::io::Source* rbpf_open_rawlog(const std::string& path,
                                              const rbpf::io::SourceOptions& options) {
    return new rbpf::io::detail::RawlogSource(path, options);
}

// Checked here: the entry point has the type rbpf-core calls it through.
static_assert(std::is_same_v<decltype(&rbpf_open_rawlog), rbpf::io::OpenRawlogFn>);
