#pragma once

#include <rbpf/filter/Engine.h>
#include <rbpf/filter/LikelihoodField.h>
#include <rbpf/filter/MotionModel.h>
#include <rbpf/filter/Particle.h>
#include <rbpf/filter/Proposal.h>
#include <rbpf/filter/RbpfParams.h>
#include <rbpf/filter/UpdateTrigger.h>

#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

namespace rbpf {
class ThreadPool;
}

namespace rbpf::filter {

/// The grid RBPF framework (DESIGN.md "Engines"): particles with copy-on-write maps and shared
/// paths, the E1 motion model, the E2 likelihood field, N_eff (E15), and two seams, a Proposal
/// and a Resampler. One process() call: u_t = o_t (-) o_{t-1}; below the update thresholds the
/// scan is skipped (kSkipped: particles follow odometry, and the proposal may refine their poses
/// on the scan, Proposal::refine; no weight update, no map insert);
/// otherwise proposal -> normalise (E15) -> resampler -> insert the scan into every map.
/// The first Step only inserts its scan. Results depend only on the seed and the Steps (per-
/// particle random streams), not on thread scheduling or count. Not thread-safe.
class RbpfEngine : public Engine {
   public:
    RbpfEngine(const RbpfParams& params, std::size_t particles, std::uint64_t seed,
               std::unique_ptr<Proposal> proposal, std::unique_ptr<Resampler> resampler);
    ~RbpfEngine() override;

    StepStats process(const io::Step& step) override;
    std::shared_ptr<const Snapshot> snapshot() const override;
    std::shared_ptr<const Snapshot> viewSnapshot() const override;
    MemoryStats memory() const override;

    const std::vector<Particle>& particles() const { return particles_; }
    /// The particle with the highest weight (ties: the one descending from the last best).
    std::size_t bestIndex() const { return best_; }
    /// Pose of particle i now: its filter pose moved by odometry since the last update, or
    /// where the proposal refined it on the skipped scans since (Particle::track).
    Pose2 displayPose(std::size_t i) const;
    std::size_t updates() const { return updates_; }
    const RbpfParams& params() const { return params_; }
    const MotionModel& motionModel() const { return motion_; }
    const LikelihoodField& observationModel() const { return observation_; }

    std::shared_ptr<const EngineState> saveState() const override;
    void restoreState(const EngineState& state) override;
    bool canWriteState() const override { return true; }
    void writeState(BinaryWriter& out) const override;
    void readState(BinaryReader& in) override;

   private:
    struct SavedState;
    /// Everything of a snapshot but the MRPT grid (viewSnapshot; snapshot() adds it).
    std::shared_ptr<Snapshot> buildSnapshot() const;
    void initialise(const io::Step& step, StepStats& stats);
    /// What the proposal and resampler see of `step`: odometry `u` since the last update, the
    /// scan's `points` (both must outlive the context).
    StepContext context(const io::Step& step, const Pose2& u, const ScanPoints& points) const;
    /// A Step without an update: every particle follows odometry `inc`, and on a scan
    /// (`with_scan`) the proposal may refine where it is (Proposal::refine).
    void follow(const io::Step& step, const Pose2& inc, bool with_scan);
    void update(const io::Step& step, const Pose2& u, StepStats& stats);
    /// Raises this update's weight increments (log-weights now minus `prev_log_w`) to the
    /// exponent cessTemperingExponent gives for params_.temper_cess.
    void temper(const std::vector<double>& prev_log_w, StepStats& stats);
    void insertScan(const io::Step& step);
    double usableRange(const io::Scan& scan) const;
    void forEachParticle(const std::function<void(std::size_t)>& fn);
    /// fn(0) .. fn(n - 1), on the pool when there is one.
    void forEachIndex(std::size_t n, const std::function<void(std::size_t)>& fn);
    void appendPaths(double t);
    std::size_t pickBest(std::size_t reference) const;

    RbpfParams params_;
    std::size_t n_;
    std::uint64_t seed_;
    std::unique_ptr<Proposal> proposal_;
    std::unique_ptr<Resampler> resampler_;
    MotionModel motion_;
    LikelihoodField observation_;
    std::vector<Particle> particles_;

    bool started_ = false;
    std::size_t steps_ = 0;
    std::size_t updates_ = 0;
    std::size_t best_ = 0;
    double last_timestamp_ = 0.0;
    Pose2 last_odometry_;    ///< last odometry seen
    Pose2 update_odometry_;  ///< odometry at the last update
    Pose2 partial_;          ///< update_odometry_ -> last_odometry_
    UpdateTrigger trigger_;  ///< odometry since the last update
    std::vector<TimedPose> odometry_path_;
    std::unique_ptr<ThreadPool> pool_;  ///< params.threads of them (0: the cores); none for 1
};

}  // namespace rbpf::filter
