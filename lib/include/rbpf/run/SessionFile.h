#pragma once

// A saved run (`rbpf map --checkpoint`, rbpf-studio's File > Save session): the filter's whole
// state (particles, maps, weights; random streams are drawn from the seed and the update count,
// so the counts are their state), what each processed step gave, how far into which log it
// got, and the configuration it runs with. `rbpf map --resume` and File > Open session go on
// from there exactly as the uninterrupted run would have (docs/SESSIONS.md).
//
// The file is gzip-compressed: "RBPF-SESSION\n", the format version (u32) and the version of
// rbpf that wrote it, then the rest (core/BinaryStream.h). Every later format keeps those
// first three, so any rbpf can say which format and version a file is.

#include <rbpf/filter/StepStats.h>

#include <cstdint>
#include <string>
#include <vector>

namespace rbpf::run {

struct SessionFile {
    static constexpr std::uint32_t kFormat = 1;

    std::uint32_t format = kFormat;
    std::string rbpf_version;  ///< of the rbpf that wrote it
    std::string filter;
    std::size_t particles = 0;
    std::uint64_t seed = 0;
    std::string config_yaml;  ///< MapConfig::toYaml with the resolved parameters
    std::string reference;    ///< MapConfig::reference
    std::string input;        ///< the log, as an absolute path
    /// What each processed step gave; their count is where in the log the run is.
    std::vector<filter::StepStats> steps;
    std::string engine_state;  ///< filter::Engine::writeState's bytes
};

/// The bytes of a session file before compression (what the fuzz target's seeds are).
std::string sessionFileBytes(const SessionFile& file);
/// Writes `file` to `path`, through `path`.part renamed over it: a run stopped while it
/// writes keeps the file it had. IoError naming the path.
void writeSessionFile(const std::string& path, const SessionFile& file);
/// IoError naming `path` when it cannot be read, is no session file, is cut short or corrupt,
/// or has a format this rbpf does not read (the message names the version that wrote it).
SessionFile readSessionFile(const std::string& path);

}  // namespace rbpf::run
