#pragma once

#include <string>

namespace rbpf::io {

/// The kinds of log a Source reads.
enum class LogFormat {
    Unknown,
    RawlogObservations,   ///< MRPT rawlog: a stream of CObservation objects
    RawlogSensoryFrames,  ///< MRPT rawlog: CActionCollection / CSensoryFrame pairs
    Carmen                ///< CARMEN text log (.log/.clf)
};

/// "rawlog-obs", "rawlog-sf", "carmen", "unknown".
std::string toString(LogFormat format);

/// Detects the format by content (gzip is looked through; text vs MRPT serialization; for
/// rawlogs, the kind of the first scan-bearing records), using the extension only when the
/// content is ambiguous. Throws IoError naming the file when missing, empty, unreadable or
/// of no known format.
LogFormat detectLogFormat(const std::string& path);

}  // namespace rbpf::io
