#pragma once

// CARMEN text logs (.log/.clf, plain or gzip): ODOM, FLASER, RLASER, ROBOTLASER1, PARAM.

#include "FileSource.h"
#include "GzStream.h"

#include <rbpf/io/OdometryInterpolator.h>

#include <memory>
#include <string>
#include <vector>

namespace rbpf::io::detail {

/// Streams a CARMEN log. A first pass counts scans and finds whether ODOM lines exist; without
/// them each laser line's own odometry fields are the odometry. Errors name file and line.
class CarmenSource : public FileSource {
   public:
    CarmenSource(const std::string& path, const SourceOptions& options);

    std::optional<Step> next() override;
    double progress() const override;
    std::string name() const override { return path_; }
    LogFormat format() const override { return LogFormat::Carmen; }
    std::size_t odometryRecords() const override { return odometry_records_; }
    std::string lastSensorLabel() const override { return last_label_; }

   private:
    struct Laser {
        Pose2 offset;
        double max_range = 0.0;  // <= 0: not given by PARAM
    };
    bool readRecord();  // false at end of file
    void parseLine(const std::vector<std::string>& tok);
    double number(const std::vector<std::string>& tok, std::size_t i) const;
    void need(const std::vector<std::string>& tok, std::size_t n) const;
    void pushScan(const std::string& label, Scan scan, const Pose2& odometry);

    std::string path_;
    SourceOptions options_;
    GzInputStream in_;
    OdometryInterpolator interp_;
    std::size_t line_no_ = 0;
    std::size_t total_scans_ = 0;
    std::size_t returned_ = 0;
    std::size_t odometry_records_ = 0;
    bool has_odom_lines_ = false;  ///< ODOM lines with increasing times, interpolated at scans
    Laser front_, rear_;
    std::size_t scans_read_ = 0;  ///< laser lines parsed into Steps
    std::string last_label_;
};

}  // namespace rbpf::io::detail
