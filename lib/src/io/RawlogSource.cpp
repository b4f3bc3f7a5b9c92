#include "RawlogSource.h"

#include <rbpf/core/Errors.h>
#include <rbpf/io/MrptTime.h>
#include <rbpf/io/ScanNormalization.h>

#include <mrpt/obs/CActionCollection.h>
#include <mrpt/obs/CActionRobotMovement2D.h>
#include <mrpt/obs/CObservation2DRangeScan.h>
#include <mrpt/obs/CObservationOdometry.h>
#include <mrpt/obs/CRawlog.h>
#include <mrpt/obs/CSensoryFrame.h>
#include <mrpt/serialization/CArchive.h>

#include <exception>

namespace rbpf::io::detail {

RawlogSource::RawlogSource(const std::string& path, const SourceOptions& options)
    : path_(path), options_(options), in_(path), interp_(InputGuard(path, options)) {}

void RawlogSource::handleObservation(const mrpt::obs::CObservation& obs) {
    if (const auto* odo = dynamic_cast<const mrpt::obs::CObservationOdometry*>(&obs)) {
        if (odometry_kind_ == OdometryKind::None) odometry_kind_ = OdometryKind::Observations;
        if (odometry_kind_ != OdometryKind::Observations) return;
        interp_.addOdometry({toSeconds(odo->timestamp),
                             {odo->odometry.x(), odo->odometry.y(), odo->odometry.phi()}},
                            records_);
        ++odometry_records_;
        return;
    }
    const auto* laser = dynamic_cast<const mrpt::obs::CObservation2DRangeScan*>(&obs);
    if (!laser) return;
    auto copy = std::make_shared<mrpt::obs::CObservation2DRangeScan>(*laser);
    Step step;
    step.scan = normalizeObservation(*copy, options_);
    step.timestamp = step.scan.timestamp;
    if (untimed_odometry_) {
        interp_.addOdometry({step.timestamp, *untimed_odometry_}, records_);
        untimed_odometry_.reset();
    } else if (format_ == LogFormat::RawlogSensoryFrames && odometry_kind_ == OdometryKind::None) {
        // No action yet: the robot is where the accumulated increments start, the origin.
        odometry_kind_ = OdometryKind::Actions;
        interp_.addOdometry({step.timestamp, accumulated_}, records_);
    }
    step.observation = std::move(copy);
    labels_.push_back(laser->sensorLabel);
    interp_.addScan(std::move(step), records_);
    ++scans_seen_;
}

void RawlogSource::handleActions(const mrpt::obs::CActionCollection& acts) {
    const auto move = acts.getActionByClass<mrpt::obs::CActionRobotMovement2D>();
    if (!move) return;
    if (odometry_kind_ == OdometryKind::None) odometry_kind_ = OdometryKind::Actions;
    if (odometry_kind_ != OdometryKind::Actions) return;
    mrpt::poses::CPose2D inc = move->rawOdometryIncrementReading;
    if (move->estimationMethod != mrpt::obs::CActionRobotMovement2D::emOdometry && move->poseChange)
        inc = move->poseChange->getMeanVal();
    accumulated_ = accumulated_.oplus({inc.x(), inc.y(), inc.phi()});
    ++odometry_records_;
    if (move->timestamp != INVALID_TIMESTAMP)
        interp_.addOdometry({toSeconds(move->timestamp), accumulated_}, records_);
    else
        untimed_odometry_ = accumulated_;
}

void RawlogSource::handle(const mrpt::serialization::CSerializable::Ptr& obj) {
    if (auto sf = std::dynamic_pointer_cast<mrpt::obs::CSensoryFrame>(obj)) {
        format_ = LogFormat::RawlogSensoryFrames;
        for (const auto& o : *sf)
            if (o) handleObservation(*o);
    } else if (auto acts = std::dynamic_pointer_cast<mrpt::obs::CActionCollection>(obj)) {
        format_ = LogFormat::RawlogSensoryFrames;
        handleActions(*acts);
    } else if (auto obs = std::dynamic_pointer_cast<mrpt::obs::CObservation>(obj)) {
        if (format_ == LogFormat::Unknown) format_ = LogFormat::RawlogObservations;
        handleObservation(*obs);
    } else if (auto raw = std::dynamic_pointer_cast<mrpt::obs::CRawlog>(obj)) {
        for (std::size_t i = 0; i < raw->size(); ++i) queued_.push_back(raw->getAsGeneric(i));
    }
}

bool RawlogSource::readRecord() {
    if (!queued_.empty()) {
        auto obj = queued_.front();
        queued_.pop_front();
        handle(obj);
        return true;
    }
    if (in_.atEnd()) return false;
    mrpt::serialization::CSerializable::Ptr obj;
    try {
        auto archive = mrpt::serialization::archiveFrom(in_);
        obj = archive.ReadObject();
    } catch (const IoError&) {
        throw;
    } catch (const std::exception& e) {
        throw IoError::at(
            path_, 0,
            "record " + std::to_string(records_ + 1) +
                ": not a readable MRPT object (truncated or corrupt): " + mrptMessage(e.what()));
    }
    ++records_;
    if (obj) handle(obj);
    return true;
}

std::optional<Step> RawlogSource::next() {
    while (!interp_.hasReady()) {
        if (!readRecord()) {
            interp_.finish();
            break;
        }
    }
    auto step = interp_.pop();
    if (!step) {
        if (scans_seen_ == 0)
            throw IoError::at(path_, 0,
                              "no laser scans (CObservation2DRangeScan) in " +
                                  std::to_string(records_) + " records");
        return std::nullopt;
    }
    last_label_ = labels_.front();
    labels_.pop_front();
    return step;
}

}  // namespace rbpf::io::detail
