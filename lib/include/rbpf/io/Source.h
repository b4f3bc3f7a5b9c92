#pragma once

#include <rbpf/io/Step.h>

#include <memory>
#include <optional>
#include <string>

namespace rbpf::io {

/// Options that shape how every source normalises scans.
struct SourceOptions {
    /// Beams longer than this carry free space only (GMapping's maxUrange); <= 0 (default): no
    /// cap at the source (the filters' max_usable_range parameter applies; live sources may cap).
    double max_usable_range = 0.0;
    /// Ranges below this are invalid (metres).
    double min_range = 0.01;
};

/// Produces Steps from a log or a device, in time order. Not thread-safe.
class Source {
   public:
    virtual ~Source() = default;
    /// The next Step, or nullopt at the end. Throws IoError naming file and line (or record)
    /// when the input is corrupt.
    virtual std::optional<Step> next() = 0;
    /// Fraction of the input consumed, in [0, 1]; negative when unknown (live).
    virtual double progress() const = 0;
    /// Human-readable name of what is read (the file path).
    virtual std::string name() const = 0;
};

/// Opens a log by content and extension: MRPT rawlog (either format, plain or gzip) or
/// CARMEN (.log/.clf, plain or .gz). Throws IoError naming the file when it cannot be read
/// or is of no known format.
std::unique_ptr<Source> openSource(const std::string& path, const SourceOptions& options = {});

}  // namespace rbpf::io
