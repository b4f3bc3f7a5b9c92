#include "RawlogSource.h"

#include "MrptObjectGuard.h"

#include <rbpf/core/AllocationLimit.h>
#include <rbpf/core/Errors.h>
#include <rbpf/io/MrptTime.h>
#include <rbpf/mrpt/Observations.h>

#include <mrpt/obs/CActionCollection.h>
#include <mrpt/obs/CActionRobotMovement2D.h>
#include <mrpt/obs/CObservation2DRangeScan.h>
#include <mrpt/obs/CObservationOdometry.h>
#include <mrpt/obs/CRawlog.h>
#include <mrpt/obs/CSensoryFrame.h>
#include <mrpt/poses/CPose3D.h>
#include <mrpt/serialization/CArchive.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <exception>
#include <new>

namespace rbpf::io::detail {

RawlogSource::RawlogSource(const std::string& path, const SourceOptions& options)
    : path_(path), options_(options), in_(path), interp_(InputGuard(path, options)) {}

namespace {

// MRPT reads a bool as the file's byte, which a corrupt record can make any value; loading that
// as a bool (or copying the scan, which loads it) is undefined. Each flag is rewritten from its
// byte, nonzero meaning true, before anything reads the scan. The intensity flag is private:
// reached through a pointer to member formed in an explicit instantiation, where the language
// does not check access ([temp.explicit]).
using ScanFlag = bool mrpt::obs::CObservation2DRangeScan::*;
ScanFlag intensityFlag();
template <ScanFlag Member>
struct FlagOf {
    friend ScanFlag intensityFlag() { return Member; }
};
template struct FlagOf<&mrpt::obs::CObservation2DRangeScan::m_has_intensity>;

void repairFlags(mrpt::obs::CObservation2DRangeScan& scan) {
    for (bool* flag : {&scan.rightToLeft, &(scan.*intensityFlag())}) {
        unsigned char byte = 0;
        std::memcpy(&byte, flag, 1);
        *flag = byte != 0;
    }
}

}  // namespace

void RawlogSource::handleObservation(mrpt::obs::CObservation& obs) {
    if (const auto* odo = dynamic_cast<const mrpt::obs::CObservationOdometry*>(&obs)) {
        if (odometry_kind_ == OdometryKind::None) odometry_kind_ = OdometryKind::Observations;
        if (odometry_kind_ != OdometryKind::Observations) return;
        interp_.addOdometry({toSeconds(odo->timestamp),
                             {odo->odometry.x(), odo->odometry.y(), odo->odometry.phi()}},
                            records_);
        ++odometry_records_;
        return;
    }
    auto* laser = dynamic_cast<mrpt::obs::CObservation2DRangeScan*>(&obs);
    if (!laser) return;
    repairFlags(*laser);
    // The beam geometry of a recorded scan: a fan within a turn, the sensor's pose finite (a
    // corrupt record gives NaN or 1e300 here, and every beam angle with it).
    const mrpt::poses::CPose3D& at = laser->sensorPose;
    if (!(laser->aperture > 0.0f && laser->aperture <= 2.0f * static_cast<float>(M_PI) + 1e-3f))
        throw IoError::at(path_, 0,
                          "record " + std::to_string(records_) + ": scan aperture " +
                              std::to_string(laser->aperture) + " rad is not within a turn");
    if (!(std::isfinite(at.x()) && std::isfinite(at.y()) && std::isfinite(at.z()) &&
          std::isfinite(at.yaw()) && std::isfinite(laser->maxRange)))
        throw IoError::at(path_, 0,
                          "record " + std::to_string(records_) +
                              ": the scan's sensor pose or maximum range is not finite");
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
    step.sensor_label = laser->sensorLabel;
    step.observation = std::make_shared<const ObjectBytes>(objectBytes(*copy));
    interp_.addScan(std::move(step), records_);
    ++scans_seen_;
}

void RawlogSource::handleActions(const mrpt::obs::CActionCollection& acts) {
    // The first odometry action. Not getActionByClass: MRPT reads an element of another class,
    // or a null object, into the collection as an empty pointer, which that dereferences.
    const mrpt::obs::CActionRobotMovement2D* move = nullptr;
    for (const auto& action : acts)
        if ((move = dynamic_cast<const mrpt::obs::CActionRobotMovement2D*>(action.get()))) break;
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
    // MRPT allocates each string and array at the length the file gives before reading it; no
    // buffer of a record can hold more than the whole file decompresses to (deflate expands at
    // most 1032 times), so a corrupt length fails at once instead of taking gigabytes. No
    // observation a 2D log holds needs a single buffer near the cap.
    constexpr std::uint64_t kMaxDeflateRatio = 1032, kCap = std::uint64_t{512} << 20;
    const std::uint64_t can_hold =
        in_.getTotalBytesCount() * (in_.isGzip() ? kMaxDeflateRatio : 1) + (1u << 20);
    MrptObjectGuard guarded(in_, records_ + 1, can_hold);
    const std::string record = "record " + std::to_string(records_ + 1);
    try {
        const AllocationLimit limit(static_cast<std::size_t>(std::min(can_hold, kCap)));
        try {
            auto archive = mrpt::serialization::archiveFrom(guarded);
            obj = archive.ReadObject();
        } catch (const std::exception&) {
            // MRPT wraps what its nested reads throw: tell the causes apart here.
            if (!guarded.refusal().empty()) throw IoError(guarded.refusal());
            if (limit.refused())
                throw IoError::at(path_, 0,
                                  record +
                                      ": corrupt: it gives a length larger than the file "
                                      "could hold");
            throw;
        }
    } catch (const IoError&) {
        throw;
    } catch (const std::exception& e) {
        throw IoError::at(path_, 0,
                          record + ": not a readable MRPT object (truncated or corrupt): " +
                              mrptMessage(e.what()));
    }
    ++records_;
    if (obj) handle(obj);
    return true;
}

std::optional<Step> RawlogSource::next() {
    auto step = interp_.next([this] { return readRecord(); });
    if (!step) {
        if (scans_seen_ == 0)
            throw IoError::at(path_, 0,
                              "no laser scans (CObservation2DRangeScan) in " +
                                  std::to_string(records_) + " records");
        return std::nullopt;
    }
    last_label_ = step->sensor_label;
    return step;
}

}  // namespace rbpf::io::detail
