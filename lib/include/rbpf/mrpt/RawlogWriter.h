#pragma once

#include <rbpf/core/Pose2.h>
#include <rbpf/io/Step.h>

#include <memory>
#include <string>

namespace rbpf::io {

/// Which of MRPT's two rawlog layouts to write.
enum class RawlogLayout {
    Observations,  ///< CObservationOdometry + CObservation2DRangeScan per step
    SensoryFrames  ///< CActionCollection (CActionRobotMovement2D increment) + CSensoryFrame
};

/// Writes Steps to an MRPT rawlog (standard MRPT serialization, readable by RawLogViewer and
/// rbpf-slam), gzip-compressed when the path ends in ".gz". Flushes after every step, so a
/// crash loses nothing already written. The first sensory-frame action carries the first
/// odometry pose as an increment from the origin, so absolute odometry survives. Not
/// thread-safe. Throws IoError naming the file when it cannot be opened or written.
class RawlogWriter {
   public:
    RawlogWriter(const std::string& path, RawlogLayout layout);
    ~RawlogWriter();
    RawlogWriter(const RawlogWriter&) = delete;
    RawlogWriter& operator=(const RawlogWriter&) = delete;

    /// Appends one step (its observation, or one built from step.scan when null).
    void write(const Step& step);
    /// Flushes and closes; further writes throw. Also done by the destructor.
    void close();
    std::size_t stepsWritten() const { return steps_; }

   private:
    class Impl;
    std::unique_ptr<Impl> impl_;
    std::string path_;
    RawlogLayout layout_;
    Pose2 last_odometry_;
    std::size_t steps_ = 0;
};

}  // namespace rbpf::io
