#pragma once

#include <string>

namespace rbpf {

/// `symbol` of the library `file_name` installed beside rbpf-core (in the build tree as in the
/// install tree), opened on first use with its symbols kept local: the parts of the project
/// that bring MRPT's heavy libraries (its observation and map classes, its ICP), so that a run
/// not needing them never loads them. The library stays loaded. Throws RuntimeError naming the
/// file and `purpose` when it cannot be opened or has no such symbol.
void* siblingLibrarySymbol(const std::string& file_name, const char* symbol,
                           const std::string& purpose);

}  // namespace rbpf
