#include <rbpf/io/LogFormat.h>
#include <rbpf/io/Source.h>

#include "CarmenSource.h"
#include "RawlogSource.h"

namespace rbpf::io {

std::unique_ptr<Source> openSource(const std::string& path, const SourceOptions& options) {
    if (detectLogFormat(path) == LogFormat::Carmen)
        return std::make_unique<detail::CarmenSource>(path, options);
    return std::make_unique<detail::RawlogSource>(path, options);
}

}  // namespace rbpf::io
