#pragma once

#include <rbpf/core/Pose2.h>
#include <rbpf/filter/Engine.h>
#include <rbpf/io/Source.h>

#include <memory>
#include <optional>
#include <vector>

namespace rbpf::run {

/// What a run has produced so far, one entry per processed Step.
struct RunRecord {
    std::vector<filter::StepStats> steps;
    std::vector<TimedPose> online;    ///< the best pose as estimated at each step
    std::vector<TimedPose> odometry;  ///< the odometry pose of each step
    /// The scan of each step as MRPT's serialized observation (shared with the Step; null when
    /// the source gave none): what map.simplemap pairs with the final path.
    std::vector<std::shared_ptr<const io::ObjectBytes>> observations;
};

/// Drives Steps from a Source through an Engine, one at a time: the one way through the data.
/// Owns both; not thread-safe (the thread that runs it owns it).
class Runner {
   public:
    Runner(std::unique_ptr<io::Source> source, filter::EnginePtr engine);

    /// Reads and processes the next Step; nullopt at the end of the source.
    std::optional<filter::StepStats> step();

    const RunRecord& record() const { return record_; }
    /// A saved run resumed (Session::resume): reads the next saved.size() Steps from the source
    /// without processing them (the engine's state is restored apart) and records each with
    /// its saved result. IoError when the source's Steps are not the saved run's (another log,
    /// or one cut shorter).
    void replay(const std::vector<filter::StepStats>& saved);
    /// Forgets the record past `steps` entries (after the engine was restored to that step);
    /// `last` is the Step processed last at that point.
    void rewindRecord(std::size_t steps, std::shared_ptr<const io::Step> last);
    /// Destroys the engine (Session::finishAndRelease); engine() must not be called after.
    void releaseEngine() { engine_.reset(); }
    filter::Engine& engine() { return *engine_; }
    const filter::Engine& engine() const { return *engine_; }
    const io::Source& source() const { return *source_; }
    /// The Step processed last (nullptr before the first).
    const std::shared_ptr<const io::Step>& lastStep() const { return last_step_; }

   private:
    void append(io::Step step, const filter::StepStats& stats);

    std::unique_ptr<io::Source> source_;
    filter::EnginePtr engine_;
    RunRecord record_;
    std::shared_ptr<const io::Step> last_step_;
};

}  // namespace rbpf::run
