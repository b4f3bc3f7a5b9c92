#include <rbpf/core/SiblingLibrary.h>
#include <rbpf/io/LogFormat.h>
#include <rbpf/io/RawlogEntry.h>
#include <rbpf/io/Source.h>

#include "CarmenSource.h"

namespace rbpf::io {

std::unique_ptr<Source> openSource(const std::string& path, const SourceOptions& options) {
    if (detectLogFormat(path) == LogFormat::Carmen)
        return std::make_unique<detail::CarmenSource>(path, options);
    // Rawlogs are MRPT's objects: read by rbpf-mrpt, loaded for the first one.
    static const auto open = reinterpret_cast<OpenRawlogFn>(siblingLibrarySymbol(
        RBPF_MRPT_LIBRARY, kOpenRawlogSymbol, "reading the MRPT rawlog " + path));
    return std::unique_ptr<Source>(open(path, options));
}

}  // namespace rbpf::io
