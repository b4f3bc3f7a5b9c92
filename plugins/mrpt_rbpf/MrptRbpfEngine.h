#pragma once

// The `mrpt-rbpf` engine: an adapter over mrpt::slam::CMetricMapBuilderRBPF, so MRPT's own
// RBPF (its four PF algorithms) runs on the same Steps as the project's filters.

#include "MrptRbpfConfig.h"

#include <rbpf/filter/Engine.h>

#include <cstdint>
#include <memory>
#include <vector>

namespace mrpt::maps {
class COccupancyGridMap2D;
}

namespace rbpf::mrpt_rbpf {

/// Each Step becomes a CActionCollection holding a CActionRobotMovement2D built from the
/// odometry increment since the previous Step (config.motion) and a CSensoryFrame holding the
/// scan, passed to processActionObservation. MRPT decides when to update the PF and insert
/// (its localize/insertion thresholds). For pfStandardProposal and pfOptimalProposal the
/// engine applies the N_eff test itself, with MRPT's own performResampling, right after the
/// update (the builder's internal BETA is set to 0): resampling after the scan insertion
/// instead of before it gives the same particle set, and N_eff before resampling is observed.
/// The auxiliary PFs draw a new particle set on every update (reported as resampled).
/// MRPT keeps one path pose per PF update; the engine maps them to Steps: the pose of a Step
/// MRPT did not update is the last updated pose composed with the odometry since then.
/// MRPT's console logging is limited to errors. MRPT's global random generator is seeded
/// with `seed` at construction, so two engines must not run interleaved in one process if
/// results are to be reproducible. Not thread-safe.
class MrptRbpfEngine : public filter::Engine {
   public:
    /// Throws ConfigError when the maps hold no occupancy grid.
    MrptRbpfEngine(const MrptRbpfConfig& config, std::uint64_t seed);
    ~MrptRbpfEngine() override;

    filter::StepStats process(const io::Step& step) override;
    std::shared_ptr<const filter::Snapshot> snapshot() const override;
    filter::MemoryStats memory() const override;

    /// MRPT PF updates done so far (the first Step counts as one).
    std::size_t updates() const { return updates_; }
    std::size_t particleCount() const;
    /// The effective MRPT options (BETA as configured, not the internal 0).
    const MrptRbpfConfig& config() const { return config_; }
    /// What the grids could hold one step on: MRPT's resampling deep-copies grids, so every
    /// particle may hold a copy of the largest (the particle count times its bytes, or the
    /// current total when that is more). The run stops when this exceeds max_map_bytes.
    double worstCaseMapBytes() const;

   private:
    /// RuntimeError naming the step and the sizes when worstCaseMapBytes() exceeds
    /// max_map_bytes.
    void checkMapMemory(std::size_t step) const;
    struct StepRecord {
        double t;
        Pose2 odometry;
        std::size_t path_index;  ///< index into MRPT's paths of the last update at or before
        Pose2 anchor_odometry;   ///< odometry at that update
    };
    std::size_t bestIndex() const;
    Pose2 lastPose(std::size_t i) const;
    /// Particle i's occupancy grid (nullptr when its map has none).
    std::shared_ptr<mrpt::maps::COccupancyGridMap2D> gridOf(std::size_t i) const;
    /// Bytes of particle i's grid (0 when it has none).
    double gridBytes(std::size_t i) const;
    /// The particle with the largest grid (the first of equals; 0 with no particles).
    std::size_t largestGrid() const;
    Pose2 poseAt(const std::vector<Pose2>& path, const StepRecord& r) const;

    std::unique_ptr<mrpt::slam::CMetricMapBuilderRBPF> builder_;
    MrptRbpfConfig config_;
    bool own_resampling_ = false;
    bool started_ = false;
    std::size_t updates_ = 0;
    Pose2 last_odometry_;
    Pose2 anchor_odometry_;  ///< odometry at the last MRPT update
    std::vector<StepRecord> steps_;
};

/// Creates the engine from `config` (makeMrptRbpfConfig).
std::unique_ptr<filter::Engine> makeMrptRbpfEngine(const filter::EngineConfig& config);

}  // namespace rbpf::mrpt_rbpf
