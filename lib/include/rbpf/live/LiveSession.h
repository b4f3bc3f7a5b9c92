#pragma once
// A live mapping session: the one path `rbpf live` and rbpf-studio's Live menu share. It starts
// the simulated robot (config.simulated), the Kobuki driver and the lidar, waits until both
// stream, and records every Step through a LiveSource. The base is driven by the scripted tour
// (WaypointPilot) or by teleoperation, both through the same driver, whose command timeout is
// the dead-man: a teleop command that is not renewed within `teleop.deadman_s` stops the base,
// even if the caller hangs. Public methods are thread-safe.

#include <rbpf/core/Pose2.h>
#include <rbpf/io/Source.h>
#include <rbpf/live/KobukiDriver.h>
#include <rbpf/live/LidarDevice.h>
#include <rbpf/live/LiveConfig.h>
#include <rbpf/live/LiveSource.h>

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace rbpf::live {

class SimulatedRobot;

class LiveSession : public std::enable_shared_from_this<LiveSession> {
   public:
    /// Starts everything and waits (config.connect_timeout_s per device) until the base has
    /// done its handshake and the lidar streams. IoError naming the device, its port and the
    /// driver's last error when one does not, or when `cancelled()` turns true while waiting.
    /// The session's Steps begin after both stream; they are recorded to `rawlog_path`.
    static std::shared_ptr<LiveSession> start(LiveConfig config, const std::string& rawlog_path,
                                              const std::function<bool()>& cancelled = {});
    ~LiveSession();
    LiveSession(const LiveSession&) = delete;
    LiveSession& operator=(const LiveSession&) = delete;

    /// The recorded Steps as a Source for a Runner (call once). It keeps the session alive;
    /// it ends after requestStop() with everything received delivered.
    std::unique_ptr<io::Source> stepSource();

    /// Simulated robot: drives its tour (config.simulation) with the WaypointPilot.
    void startTour();
    bool tourFinished() const;
    std::size_t waypointsReached() const;

    /// Teleoperation: body velocity (m/s, rad/s), clamped to config.teleop; stops the tour (the
    /// user has taken over). Renew it more often than teleop.deadman_s, or the base stops.
    void teleop(double v, double w);
    /// Stops the base now (the dead-man released).
    void stopBase();

    /// No new scans after this: the source delivers what was received, then ends.
    void requestStop();
    bool stopRequested() const;
    /// Stops tour, devices and simulator (idempotent); the destructor calls it.
    void shutdown();

    const LiveConfig& config() const { return config_; }
    const std::string& rawlogPath() const { return rawlog_path_; }
    KobukiDriver& base() { return *base_; }
    LidarDevice& lidar() { return *lidar_; }
    LiveSourceStats sourceStats() const;
    /// The simulated robot, or nullptr with hardware.
    SimulatedRobot* simulator() { return sim_.get(); }
    /// Simulated robot: its true pose in the odometry frame (the start pose is the origin),
    /// sampled every 10 ms since start; empty with hardware.
    std::vector<TimedPose> groundTruth() const;

   private:
    LiveSession(LiveConfig config, std::string rawlog_path);
    void connect(const std::function<bool()>& cancelled);

    struct Impl;
    LiveConfig config_;
    std::string rawlog_path_;
    std::unique_ptr<SimulatedRobot> sim_;
    std::unique_ptr<KobukiDriver> base_;
    std::unique_ptr<LidarDevice> lidar_;
    std::unique_ptr<LiveSource> source_;
    std::unique_ptr<Impl> impl_;
};

/// The pose of `track` (sorted by time) at `t`, interpolated; the end poses outside it.
Pose2 poseAt(const std::vector<TimedPose>& track, double t);

}  // namespace rbpf::live
