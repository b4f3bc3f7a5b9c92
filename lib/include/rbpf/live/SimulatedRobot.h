#pragma once
// The simulated robot of live mode (DESIGN.md "Live"): one simulated world (a sim preset,
// default "lab") drives a SimulatedKobuki behind a pty and a ScipSimulator on loopback TCP, so
// the real live path (KobukiDriver + CHokuyoURG) runs against it. The base starts at the first
// waypoint facing the second; the lidar ray-casts the world from the base's true pose (plus
// the mount) at each frame. The base is a disc of kobuki::kBaseRadius: it stops at walls with
// its bumpers pressed, so a teleoperated robot cannot drive through one, and a tour must keep
// the whole disc clear. Ground truth is the base's pose in the world frame.

#include <rbpf/core/Pose2.h>
#include <rbpf/live/ScipSimulator.h>
#include <rbpf/live/SimulatedKobuki.h>
#include <rbpf/sim/RobotPath.h>
#include <rbpf/sim/World.h>

#include <mrpt/containers/yaml.h>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace rbpf::live {

/// The `simulation:` section of a live config.
struct SimulatedRobotParams {
    std::string world = "lab";  ///< a sim::worldPreset name
    std::uint64_t world_seed = 1;
    /// The tour in world metres; empty: sim::exploreWaypoints (a closed loop of the free space).
    std::vector<sim::Waypoint> waypoints;
    int laps = 1;
    double speed = 0.3;         ///< m/s while driving
    double turn_rate = 0.6;     ///< rad/s, the most the pilot commands
    double range_noise = 0.01;  ///< m, Gaussian sigma on each simulated return
    std::uint64_t noise_seed = 7;
    std::uint16_t lidar_port = 0;      ///< 0: ephemeral
    Pose2 lidar_mount{0.1, 0.0, 0.0};  ///< sensor on the robot
    std::string kobuki_link;           ///< pty symlink path; empty: a temp path chosen at start()
    /// > 0: both links deliver in batches this often (s), as USB adapters and busy hosts do;
    /// readings keep the devices' own timestamps.
    double link_batch_s = 0.0;

    void validate(const std::string& key_path = "simulation") const;
    /// ConfigError naming "<key_path>.<key>" for unknown keys or bad values.
    static SimulatedRobotParams fromYaml(const mrpt::containers::yaml& node,
                                         const std::string& key_path = "simulation");
};

class SimulatedRobot {
   public:
    /// Builds the world and the tour (ConfigError for a bad preset, or a tour that crosses a
    /// wall or passes closer to one than the base's radius).
    explicit SimulatedRobot(SimulatedRobotParams params);
    ~SimulatedRobot();
    SimulatedRobot(const SimulatedRobot&) = delete;
    SimulatedRobot& operator=(const SimulatedRobot&) = delete;

    /// Opens the Kobuki pty and the SCIP port (IoError when either cannot be created).
    void start();
    void stop();

    const sim::World& world() const { return world_; }
    const std::vector<sim::Waypoint>& waypoints() const { return waypoints_; }
    /// World pose where the base started: the odometry frame's origin.
    const Pose2& startPose() const { return start_; }
    Pose2 truePose() const;            ///< world frame
    std::string kobukiPort() const;    ///< path for KobukiDriverParams::port
    std::string lidarAddress() const;  ///< "127.0.0.1:<port>" for LidarDeviceParams::port
    SimulatedKobuki& kobuki() { return *kobuki_; }
    ScipSimulator& lidar() { return *lidar_; }
    const SimulatedRobotParams& params() const { return params_; }

   private:
    SimulatedRobotParams params_;
    sim::World world_;
    std::vector<sim::Waypoint> waypoints_;
    Pose2 start_;
    std::string link_dir_;
    std::unique_ptr<SimulatedKobuki> kobuki_;
    std::unique_ptr<ScipSimulator> lidar_;
};

}  // namespace rbpf::live
