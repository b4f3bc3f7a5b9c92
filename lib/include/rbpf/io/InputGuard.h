#pragma once

#include <rbpf/core/Pose2.h>
#include <rbpf/io/Source.h>
#include <rbpf/io/Step.h>

#include <cstddef>
#include <map>
#include <optional>
#include <string>

namespace rbpf::io {

/// Checks what a source reads against SourceOptions::limits before it becomes a Step, and reports
/// a record that fails with `source` and its line (InputLimits says what is done with it). Every
/// source's OdometryInterpolator owns one, so CARMEN logs, rawlogs and live sessions share it.
class InputGuard {
   public:
    InputGuard(std::string source, const SourceOptions& options);

    /// An odometry record read at `line` (0: unknown): the pose to use. After a dropped step,
    /// later records are moved by the same correction, so the odometry stays continuous.
    TimedPose odometry(const TimedPose& record, std::size_t line);
    /// A scan's Step read at `line`: its time, beam count and ranges are checked (beams beyond
    /// the limit flagged invalid; a scan with no usable beam and NaN or infinite ranges is
    /// reported); odometry that came with it is checked as odometry().
    void scan(Step& step, std::size_t line);

   private:
    /// "message: handling" as a warning (at most kMaxWarnings, then one notice), or `message` as
    /// an IoError when strict.
    void report(std::size_t line, const std::string& message, const std::string& handling);
    void checkTime(std::optional<double>& last, double t, std::size_t line, const char* what);

    static constexpr std::size_t kMaxWarnings = 20;
    std::string source_;
    InputLimits limits_;
    std::function<void(const std::string&)> warn_;
    std::optional<TimedPose> last_raw_;  ///< the previous odometry record as read
    Pose2 last_used_;                    ///< the pose used for it
    std::optional<Pose2> correction_;    ///< applied to records since the first dropped step
    std::optional<double> last_odometry_t_, last_scan_t_;
    std::map<std::string, std::size_t> beams_;  ///< beam count of each sensor's first scan
    std::size_t warnings_ = 0;
};

}  // namespace rbpf::io
