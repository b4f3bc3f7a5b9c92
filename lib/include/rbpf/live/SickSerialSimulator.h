#pragma once
// A simulated SICK LMS2xx behind a pseudo-terminal, speaking the binary telegrams MRPT 2.5.8's
// CSickLaserSerial sends (HARDWARE.md 2.3): every host telegram gets ACK (or NAK for a bad CRC
// or an unknown command) and a reply; it answers the mode changes 0x20 (installation with the
// password, monitoring, continuous start/stop, baud switches: a pty ignores the rate), 0x31
// status, 0x74 / 0x77 configuration (which sets cm or mm mode), 0x3B FOV/resolution, and in
// continuous mode streams 0xB0 scans every period_s. Ranges come from a callback cast at the
// true beam angles (beamAngles), right to left. It can inject garbage and corrupt scans, and
// vanish and come back (like SimulatedKobuki). Public methods are thread-safe.

#include <rbpf/live/Lms2xxProtocol.h>
#include <rbpf/live/ScipSimulator.h>  // RangeFunction

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace rbpf::live {

struct SickSerialSimulatorOptions {
    /// When set, a symlink to the current pty slave kept at this path (as udev's /dev/sick),
    /// so a driver finds the device again after closeDevice() / openDevice().
    std::string link_path;
    /// Scan period in continuous mode (s). A real LMS200 at 38400 baud is line-bound to ~5 Hz.
    double period_s = 0.05;
    int fov_deg = 180;     ///< until the host sends 0x3B (100 or 180)
    int res_cdeg = 50;     ///< until the host sends 0x3B (25, 50, 100: 0.01 deg)
    bool mm_mode = false;  ///< until the host sends 0x77
    RangeFunction ranges;  ///< empty: every beam returns 1 m
};

struct SickSerialSimulatorStats {
    std::uint64_t telegrams = 0;  ///< valid host telegrams received
    std::uint64_t naks = 0;       ///< NAKs sent (bad CRC or unknown command)
    std::uint64_t bad_crc_received = 0;
    std::uint64_t garbage_bytes = 0;    ///< received bytes outside telegrams
    std::uint64_t scans = 0;            ///< good scans written
    std::uint64_t corrupted_scans = 0;  ///< scans written with a broken CRC
    std::uint64_t opens = 0;            ///< pty (re)creations
    bool continuous = false;            ///< streaming scans
    bool installation_mode = false;     ///< password accepted, not back to monitoring yet
    bool mm_mode = false;
    int fov_deg = 180;
    int res_cdeg = 50;
    int baud = 9600;  ///< the last rate the host asked the sensor to switch to
};

class SickSerialSimulator {
   public:
    /// ConfigError for a bad period, FOV or resolution.
    explicit SickSerialSimulator(SickSerialSimulatorOptions options = {});
    ~SickSerialSimulator();
    SickSerialSimulator(const SickSerialSimulator&) = delete;
    SickSerialSimulator& operator=(const SickSerialSimulator&) = delete;

    /// Opens the pty and starts the thread. Throws IoError if no pty can be created.
    void start();
    void stop();

    /// The path a driver should open: link_path when set, else the current slave.
    std::string devicePath() const;
    /// Unplug: closes the pty master (the driver sees a hang-up, EIO) and removes the link;
    /// the sensor powers down (back to monitoring mode).
    void closeDevice();
    /// Plug back in: a new pty, the link pointed at it. Throws IoError on failure.
    void openDevice();
    bool deviceOpen() const;

    /// Bytes written just before the next scan.
    void injectGarbage(const lms2xx::Bytes& bytes);
    /// The next `n` scans go out with every range set to `marker_m` and a wrong CRC.
    void corruptNextScans(unsigned n, double marker_m = 7.77);
    SickSerialSimulatorStats stats() const;

    /// Beam angles (rad, sensor frame, counter-clockwise) of an LMS2xx scan: centred on the
    /// x axis, right to left, beam i at -fov/2 + i * res; fov/res + 1 beams.
    static std::vector<double> beamAngles(int fov_deg, int res_cdeg);

   private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace rbpf::live
