#pragma once
// A peer's run in a bench (FilterSpec::peer): MRPT's rbpf-slam on the log converted to sensory
// frames, its configuration filled in per run, its outputs read back in the bench's terms.

#include <cstddef>
#include <cstdint>
#include <string>

namespace rbpf::bench {

/// The configuration template with @PARTICLES@, @SEED@ and @OUT@ replaced.
std::string fillPeerConfig(std::string text, std::size_t particles, std::uint64_t seed,
                           const std::string& out_dir);

/// What the bench measured of a finished peer process, as OUT/peer.json (the peer's report.json):
/// wall seconds, CPU seconds (user + system, from wait4) and peak resident bytes.
void writePeerFigures(const std::string& run_dir, double wall_s, double cpu_s,
                      double peak_rss_bytes);

/// rbpf-slam's outputs in `output_dir`: log_estimated_path.txt (the filter's mean after each
/// scan: step x y z yaw pitch roll time) written as `trajectory_file` (`t x y theta`, as rbpf
/// map's trajectory.txt), and the mean of log_times.txt's per-step times (ms, wall). Throws
/// IoError naming the file and line when one is missing or malformed.
double convertPeerOutput(const std::string& output_dir, const std::string& trajectory_file);

}  // namespace rbpf::bench
