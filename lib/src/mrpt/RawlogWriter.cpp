#include <rbpf/mrpt/RawlogWriter.h>

#include "GzStream.h"

#include <rbpf/core/Errors.h>
#include <rbpf/mrpt/Observations.h>

#include <mrpt/obs/CActionCollection.h>
#include <mrpt/obs/CActionRobotMovement2D.h>
#include <mrpt/obs/CObservation2DRangeScan.h>
#include <mrpt/obs/CObservationOdometry.h>
#include <mrpt/obs/CSensoryFrame.h>
#include <mrpt/serialization/CArchive.h>

#include <exception>

namespace rbpf::io {

class RawlogWriter::Impl {
   public:
    Impl(const std::string& path, bool gzip) : out(path, gzip) {}
    detail::FileOutputStream out;
};

namespace {
bool hasGzSuffix(const std::string& p) {
    return p.size() >= 3 && p.compare(p.size() - 3, 3, ".gz") == 0;
}
}  // namespace

RawlogWriter::RawlogWriter(const std::string& path, RawlogLayout layout)
    : impl_(std::make_unique<Impl>(path, hasGzSuffix(path))), path_(path), layout_(layout) {}

RawlogWriter::~RawlogWriter() = default;

void RawlogWriter::write(const Step& step) {
    if (!impl_) throw IoError::at(path_, 0, "write after close");
    auto scan = step.observation ? observationOf(step) : makeObservation(step.scan, "LASER");
    const auto stamp = mrpt::Clock::fromDouble(step.timestamp);
    scan->timestamp = stamp;
    const mrpt::poses::CPose2D odometry(step.odometry.x, step.odometry.y, step.odometry.theta);
    try {
        auto archive = mrpt::serialization::archiveFrom(impl_->out);
        if (layout_ == RawlogLayout::Observations) {
            if (step.has_odometry) {
                mrpt::obs::CObservationOdometry odo;
                odo.sensorLabel = "ODOMETRY";
                odo.timestamp = stamp;
                odo.odometry = odometry;
                archive << odo;
            }
            archive << *scan;
        } else {
            if (step.has_odometry) {
                // Increment since the previous step; the first one is from the origin.
                const Pose2 inc = step.odometry.ominus(last_odometry_);
                mrpt::obs::CActionRobotMovement2D move;
                mrpt::obs::CActionRobotMovement2D::TMotionModelOptions model;
                move.computeFromOdometry(mrpt::poses::CPose2D(inc.x, inc.y, inc.theta), model);
                move.timestamp = stamp;
                mrpt::obs::CActionCollection acts;
                acts.insert(move);
                archive << acts;
                last_odometry_ = step.odometry;
            }
            mrpt::obs::CSensoryFrame sf;
            sf.insert(scan);
            archive << sf;
        }
        impl_->out.flush();
    } catch (const IoError&) {
        throw;
    } catch (const std::exception& e) {
        throw IoError::at(path_, 0, std::string("cannot write step: ") + e.what());
    }
    ++steps_;
}

void RawlogWriter::close() {
    if (!impl_) return;
    auto impl = std::move(impl_);
    impl->out.close();
}

}  // namespace rbpf::io
