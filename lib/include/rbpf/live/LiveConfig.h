#pragma once
// What `rbpf live` runs from: the `rbpf map` settings (filter, source, output sections, same
// keys as run::MapConfig) plus the devices (`kobuki:`, `lidar:`), the simulated robot
// (`simulation:`) and the session (`simulated`, `duration_s`, `connect_timeout_s`). Example:
//
//   kobuki: {port: /dev/kobuki, use_gyro_heading: true}
//   lidar:
//     driver: hokuyo            # hokuyo | sick-serial | sick-lms100 | rplidar
//     port: 192.168.0.10:10940  # or /dev/ttyACM0
//     pose_x: 0.10              # sensor on the robot: m, and pose_yaw_deg in degrees
//     mrpt: {HOKUYO_HS_mode: false}   # extra MRPT ini keys, passed through
//   filter: {name: annealed-ga, particles: 30, seed: 1}
//   duration_s: 0               # 0: until Ctrl-C
//   teleop: {max_linear: 0.3, max_angular: 1.0, deadman_s: 0.5}   # m/s, rad/s, s
//
// With `simulated: true` (or `rbpf live --simulated`) the kobuki/lidar ports are replaced by
// the simulated robot's pty and SCIP port; `simulation:` shapes it (SimulatedRobotParams).

#include <rbpf/live/KobukiDriverParams.h>
#include <rbpf/live/LidarDevice.h>
#include <rbpf/live/SimulatedRobot.h>
#include <rbpf/run/MapConfig.h>

#include <string>

namespace rbpf::live {

/// The `teleop:` section: what the GUI's keys and pad may command.
struct TeleopLimits {
    double max_linear = 0.3;   ///< m/s
    double max_angular = 1.0;  ///< rad/s
    double deadman_s = 0.5;    ///< the base stops this long after the last command (s)
};

struct LiveConfig {
    run::MapConfig map;
    bool simulated = false;
    double duration_s = 0.0;  ///< 0: until SIGINT (hardware) or the end of the tour (simulated)
    double connect_timeout_s = 10.0;  ///< both devices must stream within this (s)
    KobukiDriverParams kobuki;
    LidarDeviceParams lidar;
    SimulatedRobotParams simulation;
    TeleopLimits teleop;

    /// Applies a live YAML file. ConfigError naming the file and key path for unknown keys or
    /// bad values; IoError when it cannot be read.
    void applyYamlFile(const std::string& path);
};

}  // namespace rbpf::live
