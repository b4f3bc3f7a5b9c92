#pragma once

// The entry point by which rbpf-core opens a rawlog through rbpf-mrpt (core/SiblingLibrary.h).

#include <rbpf/io/Source.h>

#include <string>

namespace rbpf::io {

/// A new RawlogSource over `path`; throws what its constructor throws (IoError naming the file).
using OpenRawlogFn = Source* (*)(const std::string& path, const SourceOptions& options);
/// The name rbpf-mrpt exports it under.
constexpr const char* kOpenRawlogSymbol = "rbpf_open_rawlog";

}  // namespace rbpf::io
