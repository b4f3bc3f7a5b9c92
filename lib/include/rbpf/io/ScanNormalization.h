#pragma once

#include <rbpf/io/Scan.h>
#include <rbpf/io/Source.h>

namespace rbpf::io {

/// Flags each beam of `scan` (ranges, max_range set) and sets max_usable_range from `options`.
void flagBeams(Scan& scan, const SourceOptions& options);

}  // namespace rbpf::io
