#pragma once
// A 2D lidar through MRPT's hwdrivers (HARDWARE.md 2): CHokuyoURG over USB/serial or
// Ethernet, CSickLaserSerial, CLMS100Eth, CRoboPeakLidar (MRPT 2.5.8 on Debian is built with
// MRPT_HAS_ROBOPEAK_LIDAR). A background thread polls the driver and stamps every scan with
// the time it was made on the host clock (mrpt::Clock, the one KobukiDriver stamps odometry
// with): the driver's stamp (for CHokuyoURG the sensor's own ms counter) through a DeviceClock,
// so a busy host or a batching link does not delay it. A driver-side reconnect (CHokuyoURG's
// "connection lost") or lost_timeout_s without a scan marks the link lost; if the driver does not
// recover within open_timeout_s more, it is destroyed and reopened every reconnect_period_s. Driver
// log errors go to status().last_error, not the console. Public methods are thread-safe; nothing
// throws out of the thread (failures show in status()).

#include <rbpf/core/Pose2.h>
#include <rbpf/live/KobukiDriver.h>

#include <mrpt/containers/yaml.h>
#include <mrpt/obs/CObservation2DRangeScan.h>

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace rbpf::live {

/// The `lidar:` section of a live config.
struct LidarDeviceParams {
    /// hokuyo | sick-serial | sick-lms100 | rplidar (MRPT class names are accepted too).
    std::string driver = "hokuyo";
    /// A tty path (/dev/ttyACM0, a pty slave), or host:port for Ethernet (hokuyo, sick-lms100).
    std::string port = "/dev/ttyACM0";
    int baud = 0;  ///< sick-serial only; 0: the driver's default (38400)
    Pose2 pose;    ///< sensor on the robot (m, rad; YAML pose_x, pose_y, pose_yaw_deg)
    double pose_z = 0.0;
    std::string label = "LIDAR";
    double lost_timeout_s = 1.0;      ///< no scan for this long (once streaming): link lost
    double open_timeout_s = 5.0;      ///< a fresh driver gets this long to deliver a scan
    double reconnect_period_s = 0.5;  ///< delay between reopen attempts
    /// Extra MRPT ini keys for the driver section (YAML `mrpt: {key: value}`), e.g.
    /// HOKUYO_motorSpeed_rpm, reduced_fov, intensity.
    std::map<std::string, std::string> mrpt;

    /// The MRPT class the driver name maps to (CHokuyoURG, ...). ConfigError naming
    /// "<key_path>.driver" for an unknown one.
    std::string mrptClass(const std::string& key_path = "lidar") const;
    /// The beams' real span for sick-serial: mrpt.FOV, 180 or 100 (deg), 180 without it (MRPT
    /// 2.5.8's CSickLaserSerial reports 180 either way); 180 for the other drivers. ConfigError
    /// naming "<key_path>.mrpt.FOV" for any other value.
    double sickFovDeg(const std::string& key_path = "lidar") const;
    /// The ini text (section [LIDAR]) MRPT's loadConfig reads.
    std::string toIni() const;
    void validate(const std::string& key_path = "lidar") const;
    /// Defaults overridden by `node`'s keys; unknown keys or bad values throw ConfigError naming
    /// "<key_path>.<key>".
    static LidarDeviceParams fromYaml(const mrpt::containers::yaml& node,
                                      const std::string& key_path = "lidar");
};

/// One scan, stamped when it was made.
struct LidarScan {
    double t = 0.0;  ///< host clock (mrpt::Clock::toDouble), s; also obs->timestamp
    mrpt::obs::CObservation2DRangeScan::Ptr obs;
};

struct LidarDeviceStatus {
    LinkStatus link = LinkStatus::Stopped;
    std::string last_error;
    std::uint64_t scans = 0;       ///< scans received since start()
    std::uint64_t opens = 0;       ///< driver instances created
    std::uint64_t lost_count = 0;  ///< times the link was lost
    std::uint64_t reconnects = 0;  ///< times scans came back after a loss
    /// Scans carry the time they were made. CHokuyoURG stamps the first 10 scans of a
    /// connection with their arrival, and the sensor's clock after that.
    bool stamps_settled = false;
};

class LidarDevice {
   public:
    /// Validates `params` (ConfigError); opens nothing yet.
    explicit LidarDevice(LidarDeviceParams params);
    ~LidarDevice();
    LidarDevice(const LidarDevice&) = delete;
    LidarDevice& operator=(const LidarDevice&) = delete;

    /// Starts the thread; a device that cannot be opened yet is retried (see status()).
    void start();
    void stop();  ///< joins the thread; idempotent

    /// Drains the scans received since the last call, oldest first.
    std::vector<LidarScan> takeScans();
    LidarDeviceStatus status() const;
    /// Waits until `pred(status())` holds (re-checked on every scan and status change).
    bool waitUntil(const std::function<bool(const LidarDeviceStatus&)>& pred,
                   double timeout_s) const;

   private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace rbpf::live
