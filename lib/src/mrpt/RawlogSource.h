#pragma once

// MRPT rawlogs, plain or gzip, in either layout: a stream of observations, or
// CActionCollection / CSensoryFrame pairs (also the legacy single-CRawlog-object file).

#include "FileSource.h"
#include "GzStream.h"

#include <rbpf/io/OdometryInterpolator.h>

#include <mrpt/serialization/CSerializable.h>

#include <deque>
#include <optional>
#include <string>

namespace mrpt::obs {
class CObservation;
class CActionCollection;
}  // namespace mrpt::obs

namespace rbpf::io::detail {

/// Streams an MRPT rawlog. Odometry comes from CObservationOdometry records or from the
/// accumulated CActionRobotMovement2D increments, whichever appears first (the other kind is
/// then ignored). An action without timestamp takes the time of the following scan.
class RawlogSource : public FileSource {
   public:
    RawlogSource(const std::string& path, const SourceOptions& options);

    std::optional<Step> next() override;
    double progress() const override { return in_.progress(); }
    std::string name() const override { return path_; }
    LogFormat format() const override { return format_; }
    std::size_t odometryRecords() const override { return odometry_records_; }
    std::string lastSensorLabel() const override { return last_label_; }

   private:
    enum class OdometryKind { None, Observations, Actions };
    bool readRecord();  // false at end of file
    void handle(const mrpt::serialization::CSerializable::Ptr& obj);
    void handleObservation(mrpt::obs::CObservation& obs);
    void handleActions(const mrpt::obs::CActionCollection& acts);

    std::string path_;
    SourceOptions options_;
    GzInputStream in_;
    OdometryInterpolator interp_;
    std::deque<mrpt::serialization::CSerializable::Ptr> queued_;  // from a CRawlog container
    std::size_t records_ = 0;
    std::size_t scans_seen_ = 0;
    std::size_t odometry_records_ = 0;
    LogFormat format_ = LogFormat::Unknown;
    OdometryKind odometry_kind_ = OdometryKind::None;
    Pose2 accumulated_;
    std::optional<Pose2> untimed_odometry_;  // an action's pose waiting for the next scan time
    std::string last_label_;
};

}  // namespace rbpf::io::detail
