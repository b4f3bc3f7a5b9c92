#pragma once

#include <rbpf/io/LogFormat.h>
#include <rbpf/io/Source.h>

#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace rbpf::io {

/// One laser sensor of a log, as `rbpf info` describes it.
struct SensorSummary {
    std::string label;
    std::size_t scans = 0;
    std::vector<std::size_t> beam_counts;  ///< distinct counts, ascending
    double aperture = 0.0;                 ///< radians, (N-1)*increment of the widest scan
    double angle_min = 0.0;                ///< radians, robot frame (sensor yaw included)
    double angle_max = 0.0;
    double max_range = 0.0;  ///< metres, largest sensor max range seen
};

/// What a log holds: counts, time span, rates, beam layout, data quality.
struct LogSummary {
    std::string path;
    LogFormat format = LogFormat::Unknown;
    std::size_t scans = 0;
    std::size_t odometry_records = 0;  ///< raw records (ODOM lines, odometry obs., actions)
    double first_time = 0.0;           ///< seconds
    double last_time = 0.0;
    double duration = 0.0;            ///< seconds
    double scan_rate = 0.0;           ///< Hz, (scans-1)/duration; 0 when undefined
    std::size_t time_repeats = 0;     ///< scans stamped the same as the scan before
    std::size_t time_steps_back = 0;  ///< scans stamped earlier than the scan before
    std::vector<SensorSummary> sensors;
    std::size_t beams = 0;
    std::size_t invalid_beams = 0;
    double invalid_fraction = 0.0;      ///< invalid / beams
    double odometry_path_length = 0.0;  ///< metres, along the odometry at the scans
};

/// A Source that summarises the Steps it passes on: a log read once gives both its Steps and
/// its summary (what rbpf-studio shows of a log it opens).
class SummarizingSource : public Source {
   public:
    /// `source` as openSource made it (its format and record counts are asked of it).
    SummarizingSource(std::unique_ptr<Source> source, std::string path);
    ~SummarizingSource() override;

    std::optional<Step> next() override;
    double progress() const override { return source_->progress(); }
    std::string name() const override { return source_->name(); }
    /// What was read so far: the whole log once next() returned nullopt.
    LogSummary summary() const;

   private:
    struct Acc;
    std::unique_ptr<Source> source_;
    std::unique_ptr<Acc> acc_;
};

/// Reads the whole log once. Throws IoError as openSource/Source::next do.
LogSummary summarizeLog(const std::string& path, const SourceOptions& options = {});

/// Human-readable lines, and a JSON object (stable keys, for scripts and the GUI).
std::string formatText(const LogSummary& summary);
std::string formatJson(const LogSummary& summary);

}  // namespace rbpf::io
