#pragma once

#include <rbpf/io/Step.h>

#include <functional>
#include <memory>
#include <optional>
#include <string>

namespace rbpf::io {

/// What input is plausible. Every source checks each record against these (io::InputGuard, in
/// its OdometryInterpolator) and reports one that fails with its file and line: a warning, or
/// with `strict` an IoError (exit 2). Without `strict`: an odometry step faster than max_speed or
/// max_turn_rate is dropped (taken as no motion; the scan matching finds the robot again), a
/// time jump is kept, beams beyond max_range are flagged invalid. NaN or infinite times or
/// odometry are always an IoError.
struct InputLimits {
    double max_speed = 5.0;       ///< m/s between odometry records
    double max_turn_rate = 10.0;  ///< rad/s between odometry records
    /// Seconds: the least time a step with a positive time is credited with.
    double min_dt = 0.1;
    /// Seconds credited to a step with no usable time (zero or negative, as where a log stamps
    /// every line alike, or across a time jump): such a step may be max_speed * untimed_dt long.
    double untimed_dt = 1.0;
    double max_time_gap = 3600.0;  ///< s; a larger jump of the timestamps, either way, is reported
    double max_range = 1000.0;     ///< m; no 2D range sensor reaches further
    bool strict = false;
};

/// Options that shape how every source normalises scans.
struct SourceOptions {
    /// Beams longer than this carry free space only (GMapping's maxUrange); <= 0 (default): no
    /// cap at the source (the filters' max_usable_range parameter applies; live sources may cap).
    double max_usable_range = 0.0;
    /// Ranges below this are invalid (metres).
    double min_range = 0.01;
    InputLimits limits;
    /// Receives each input warning ("file:line: ..."); empty: printed to stderr as
    /// "warning: file:line: ...".
    std::function<void(const std::string&)> warn;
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
