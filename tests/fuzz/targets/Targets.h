#pragma once
// The fuzz targets (docs/RELIABILITY.md): each takes one input and runs it through a reader or
// decoder the way the product does. A target returns normally for any input the code rejects
// with its documented error (rbpf::IoError, rbpf::ConfigError, a decoder's false or nullopt);
// anything else (a crash, a sanitizer report, another exception, a broken invariant, which
// aborts) is a defect. The libFuzzer executables (RBPF_FUZZ=ON) and the corpus replay test
// (FuzzCorpus_test) call the same functions.
#include <cstddef>
#include <cstdint>
#include <string>

namespace rbpf::fuzz {

using Target = int (*)(const std::uint8_t* data, std::size_t size);

int carmenReader(const std::uint8_t* data, std::size_t size);
int rawlogReader(const std::uint8_t* data, std::size_t size);
int kobukiPackets(const std::uint8_t* data, std::size_t size);
int scipCommands(const std::uint8_t* data, std::size_t size);
int sickCola(const std::uint8_t* data, std::size_t size);
int sickLms2xx(const std::uint8_t* data, std::size_t size);
int yamlConfig(const std::uint8_t* data, std::size_t size);
int setAssignments(const std::uint8_t* data, std::size_t size);
int sessionFile(const std::uint8_t* data, std::size_t size);

/// Writes `size` bytes to one file per process and `suffix` (rewritten for every input; fuzzing
/// is single-threaded) and returns its path.
std::string writeInputFile(const void* data, std::size_t size, const char* suffix);

/// Aborts with `what` when `ok` is false: an invariant the code promises, checked on every input.
void require(bool ok, const char* what);

}  // namespace rbpf::fuzz
