#pragma once
// A simulated Kobuki behind a pseudo-terminal: the slave path is opened exactly like a real
// /dev/ttyUSB0. The base moves, and its firmware ms counter runs, in real time. A thread streams
// feedback at 50 Hz (IDs 1, 3, 4, 5, 6, 13, 16) from a SimulatedBase driven by the Base Control
// commands it receives, answers Request Extra with IDs 10, 11, 19 and Get Controller Gain with
// ID 21 in the next packet, and can inject faults (garbage bytes, bad checksums), deliver in
// batches, or vanish and come back. Given a world's collision test it stops at walls and presses
// its bumpers. Public methods are thread-safe.

#include <rbpf/core/Pose2.h>
#include <rbpf/live/KobukiProtocol.h>
#include <rbpf/live/SimulatedBase.h>

#include <cstdint>
#include <functional>
#include <memory>
#include <string>

namespace rbpf::live {

struct SimulatedKobukiOptions {
    /// When set, a symlink to the current pty slave kept at this path (as udev's /dev/kobuki),
    /// so a driver finds the device again after closeDevice() / openDevice().
    std::string link_path;
    double period_s = 0.02;  ///< feedback period (50 Hz)
    /// > 0: feedback is held and written every batch_s, as a USB serial adapter's latency
    /// timer or a busy host delivers it; the packets keep their own timestamps.
    double batch_s = 0.0;
    std::uint16_t initial_left_ticks = 0;
    std::uint16_t initial_right_ticks = 0;
    std::uint16_t initial_timestamp_ms = 0;
    kobuki::Version hardware{1, 0, 4};
    kobuki::Version firmware{1, 2, 0};
    kobuki::UniqueDeviceId udid{0x00530036, 0x33315104, 0x37363831};
    kobuki::ControllerGains gains{};
    double battery_v = 16.5;
    bool stream_raw_gyro = true;
    /// A world's collision test: true where the base would overlap a wall. When set, the base
    /// stops where it touches one (its wheels stall; a round base still turns on the spot), and
    /// while a wall is within 1 mm the bumper facing it reads pressed (the front half in three
    /// 60 deg thirds: right, centre, left).
    std::function<bool(const Pose2&)> collides;
};

struct SimulatedKobukiStats {
    std::uint64_t ticks = 0;            ///< simulation steps
    std::uint64_t packets_sent = 0;     ///< feedback packets written to the pty
    std::uint64_t command_packets = 0;  ///< valid command frames received
    std::uint64_t base_controls = 0;
    std::uint64_t request_extras = 0;
    std::uint64_t bad_checksums_received = 0;
    std::uint64_t malformed_received = 0;
};

class SimulatedKobuki {
   public:
    explicit SimulatedKobuki(SimulatedKobukiOptions options = {});
    ~SimulatedKobuki();
    SimulatedKobuki(const SimulatedKobuki&) = delete;
    SimulatedKobuki& operator=(const SimulatedKobuki&) = delete;

    /// Opens the pty and starts streaming. Throws IoError if no pty can be created.
    void start();
    void stop();

    /// The path a driver should open: link_path when set, else the current slave.
    std::string devicePath() const;
    std::string slavePath() const;

    /// Unplug: closes the pty master (the driver sees a hang-up) and removes the link. The base
    /// keeps moving under its last command.
    void closeDevice();
    /// Plug back in: a new pty, the link pointed at it. Throws IoError on failure.
    void openDevice();
    bool deviceOpen() const;

    /// Bytes written just before the next feedback packet.
    void injectGarbage(const kobuki::Bytes& bytes);
    /// The next `n` feedback packets go out with a wrong checksum.
    void corruptNextPackets(unsigned n);
    /// Bumper flags pressed whatever the world (ORed with those of a contact).
    void setBumper(std::uint8_t flags);
    void setCliff(std::uint8_t flags);
    void setWheelDrop(std::uint8_t flags);
    void setBatteryVoltage(double volts);

    /// Where the base is now (while running: its last tick carried on to the present).
    Pose2 truePose() const;
    kobuki::BaseControl lastCommand() const;
    SimulatedKobukiStats stats() const;
    /// Runs `fn` on the base under the simulator's lock (for a world, or a test's setup).
    void withBase(const std::function<void(kobuki::SimulatedBase&)>& fn);

   private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace rbpf::live
