#pragma once
// Kobuki base driver over a serial port (HARDWARE.md 1): a background thread reads the 50 Hz
// feedback stream, integrates encoder odometry (optionally with the gyro heading), runs the
// version/UDID handshake, sends one Base Control per feedback packet, enforces the safety stop
// and reconnects when the device vanishes and comes back. Public methods are thread-safe;
// nothing throws out of the thread (failures show in status()).

#include <rbpf/core/Pose2.h>
#include <rbpf/live/KobukiDriverParams.h>
#include <rbpf/live/KobukiProtocol.h>

#include <mrpt/obs/CObservationOdometry.h>

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace rbpf::live {

enum class LinkStatus {
    Stopped,       ///< start() not called, or stop() called
    Connecting,    ///< first connection: opening the port or waiting for the handshake
    Connected,     ///< streaming, handshake done (versions and UDID read)
    Lost,          ///< read error, hang-up or no packet for lost_timeout_s; port closed
    Reconnecting,  ///< after a loss: reopening the port or redoing the handshake
    Incompatible,  ///< firmware major version is not 1: streaming, all motion refused
};
const char* toString(LinkStatus s);

/// One odometry reading, stamped when its packet arrived.
struct OdometrySample {
    double t = 0.0;  ///< when the base made it: its ms counter on the host clock (DeviceClock), s
    std::uint16_t firmware_ms = 0;  ///< the base's own timestamp (wraps at 65536)
    Pose2 pose;                     ///< reported odometry (gyro heading when enabled)
    Pose2 encoder_pose;             ///< encoders only
    double v = 0.0;                 ///< m/s, forward
    double w = 0.0;                 ///< rad/s (gyro rate when the gyro heading is used)
    std::uint16_t left_ticks = 0, right_ticks = 0;
    bool has_gyro = false;
};

enum class BatteryLevel { Unknown, Dangerous, Low, Healthy };

struct BatteryState {
    double voltage = 0.0;  ///< V
    double percent = 0.0;  ///< 0 at battery_dangerous_v, 100 at battery_capacity_v
    BatteryLevel level = BatteryLevel::Unknown;
    bool charging = false, charged = false, on_adapter = false;
};

struct SafetyState {
    std::uint8_t bumper = 0, cliff = 0, wheel_drop = 0;  ///< raw flags of the last packet
    bool forward_blocked = false;  ///< bumper or cliff: forward motion refused
    bool motion_blocked = false;   ///< wheel drop (or incompatible firmware): all motion refused
    std::uint64_t refused_commands = 0;  ///< Base Controls replaced by a stop
};

struct VersionInfo {
    kobuki::Version hardware, firmware;
    kobuki::UniqueDeviceId udid;
    bool firmware_supported = false;    ///< major == 1
    bool firmware_recommended = false;  ///< 1.1.4 or 1.2.0
};

struct KobukiDriverStatus {
    LinkStatus link = LinkStatus::Stopped;
    std::string last_error;     ///< why the link was last lost or could not open
    std::uint64_t packets = 0;  ///< valid feedback packets
    std::uint64_t bad_checksums = 0;
    std::uint64_t malformed = 0;  ///< bad LENGTH or undecodable payloads
    std::uint64_t discarded_bytes = 0;
    std::uint64_t lost_count = 0;  ///< times the link was lost
    std::uint64_t reconnects = 0;  ///< times it came back (handshake done again)
    std::optional<VersionInfo> version;
    std::optional<kobuki::ControllerGains> gains;
    BatteryState battery;
    SafetyState safety;
    kobuki::BaseControl last_sent;  ///< the Base Control last written
};

class KobukiDriver {
   public:
    /// Validates `params` (ConfigError); does not open the port yet.
    explicit KobukiDriver(KobukiDriverParams params);
    ~KobukiDriver();
    KobukiDriver(const KobukiDriver&) = delete;
    KobukiDriver& operator=(const KobukiDriver&) = delete;

    /// Starts the thread. A missing device is not an error: it keeps trying (status shows it).
    void start();
    /// Sends a stop if connected, then joins the thread. Idempotent.
    void stop();

    /// Raw Base Control (speed mm/s of the outer wheel, radius mm; HARDWARE.md 1.4).
    void setBaseControl(const kobuki::BaseControl& c);
    /// Body velocity (m/s, rad/s), mapped to Base Control.
    void setVelocity(double v, double w);
    void stopMotion() { setBaseControl({}); }
    /// Pose back to (0, 0, 0); the gyro offset is re-taken from the next reading.
    void resetOdometry();

    KobukiDriverStatus status() const;
    /// Drains the odometry samples received since the last call, oldest first.
    std::vector<OdometrySample> takeSamples();
    /// The newest sample, if any arrived.
    std::optional<OdometrySample> latest() const;

    /// Waits until `pred(status())` holds (re-checked after every packet and status change);
    /// false on timeout.
    bool waitUntil(const std::function<bool(const KobukiDriverStatus&)>& pred,
                   double timeout_s) const;

   private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

/// An odometry sample as an MRPT observation (pose, encoder ticks, local velocity).
mrpt::obs::CObservationOdometry::Ptr toObservation(const OdometrySample& s,
                                                   const std::string& sensor_label = "KOBUKI");

}  // namespace rbpf::live
