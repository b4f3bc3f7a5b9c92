#pragma once
// Drives a Kobuki through world-frame waypoints with the real driver's Base Control commands
// (KobukiDriver::setVelocity): turn on the spot towards the next waypoint, then drive with a
// proportional heading correction, a waypoint reached within `reach_m`. The world pose is
// `start` (+) the driver's odometry. A thread runs the loop at 50 Hz; thread-safe.

#include <rbpf/core/Pose2.h>
#include <rbpf/live/KobukiDriver.h>
#include <rbpf/sim/RobotPath.h>

#include <atomic>
#include <cstddef>
#include <thread>
#include <vector>

namespace rbpf::live {

struct WaypointPilotParams {
    double speed = 0.3;      ///< m/s
    double turn_rate = 0.6;  ///< rad/s
    double reach_m = 0.08;
    double heading_tolerance = 0.12;  ///< rad: turn on the spot beyond this
    int laps = 1;  ///< the tour is driven this many times (closed back to the first waypoint)
};

class WaypointPilot {
   public:
    WaypointPilot(KobukiDriver& driver, std::vector<sim::Waypoint> waypoints, Pose2 start,
                  WaypointPilotParams params);
    ~WaypointPilot();
    WaypointPilot(const WaypointPilot&) = delete;
    WaypointPilot& operator=(const WaypointPilot&) = delete;

    void start();
    void stop();                                      ///< stops the robot and joins; idempotent
    bool finished() const { return finished_; }       ///< the whole tour is done (robot stopped)
    std::size_t reached() const { return reached_; }  ///< waypoints reached so far

   private:
    void run();
    KobukiDriver& driver_;
    std::vector<sim::Waypoint> route_;
    Pose2 start_;
    WaypointPilotParams params_;
    std::thread thread_;
    std::atomic<bool> running_{false};
    std::atomic<bool> finished_{false};
    std::atomic<std::size_t> reached_{0};
};

}  // namespace rbpf::live
