#pragma once
// A simulated Hokuyo URG on a loopback TCP port (the UST/UTM Ethernet models) or on a
// pseudo-terminal (a URG on USB, /dev/ttyACM0), speaking SCIP 2.0 exactly as MRPT 2.5.8's
// CHokuyoURG expects (HARDWARE.md 3.3-3.5): one client at a time, back to accept after a
// disconnect (serial: after the host closes the tty), replies to
// QT/SCIP2.0/SS/BM/HS/CR/PP/VV/II/MD/ME at once, and streams one MD frame per scan period (each
// frame one write, or batches of them) with a monotonic 24-bit ms timestamp. The ranges come from a
// callback, cast at the beam angles MRPT will assign them (its aperture convention, centred on +X),
// so the scan MRPT builds matches the simulated world exactly. On a serial link "SS<baud>" is
// acknowledged and otherwise ignored (a pty has no baud rate; CHokuyoURG sends SS115200 and
// switches its port between 19200 and 115200 while opening). Public methods are thread-safe.

#include <rbpf/live/ScipProtocol.h>

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace rbpf::live {

/// Fills `ranges` (metres, one per angle; <= 0 or beyond the model's DMAX: no return) for beams
/// at `angles` (radians, sensor frame, counter-clockwise), at this instant.
using RangeFunction =
    std::function<void(const std::vector<double>& angles, std::vector<double>& ranges)>;

struct ScipSimulatorOptions {
    std::uint16_t port = 0;  ///< 0: an ephemeral port (see port())
    /// Non-empty: serve on a pty instead of TCP (no listener), with a symlink to its slave kept
    /// at this absolute path (as udev's /dev/hokuyo), so a driver finds it again after
    /// closeDevice() / openDevice().
    std::string serial_link;
    scip::SensorModel model;
    RangeFunction ranges;  ///< empty: every beam returns 1 m
    /// > 0: frames are held and written every batch_s (a busy network, a USB adapter's
    /// latency timer); each keeps the timestamp of when it was made.
    double batch_s = 0.0;
};

inline constexpr std::size_t kRecentFrames = 16;

struct ScipSimulatorStats {
    std::uint64_t connections = 0;  ///< clients accepted (serial: times the tty was opened)
    std::uint64_t commands = 0;     ///< command lines received
    std::uint64_t frames = 0;       ///< MD/ME data frames sent
    std::uint64_t unknown = 0;      ///< commands answered 0E
    /// Host time the last frame written (or being written) was made (mrpt::Clock, s).
    double last_frame_time = 0.0;
    /// When each of the last kRecentFrames frames written was made, oldest first: a scan's stamp
    /// is compared with its own frame's even when the next one was written meanwhile. Recorded
    /// before the frames are written, so a reader that has a scan finds its frame here.
    std::vector<double> recent_frame_times;
    std::uint64_t opens = 0;  ///< serial: pty (re)creations
};

class ScipSimulator {
   public:
    explicit ScipSimulator(ScipSimulatorOptions options);
    ~ScipSimulator();
    ScipSimulator(const ScipSimulator&) = delete;
    ScipSimulator& operator=(const ScipSimulator&) = delete;

    /// Binds 127.0.0.1:port (or creates the pty and its link) and starts the server thread.
    /// Throws IoError when it cannot bind or create the pty, ConfigError for a relative
    /// serial_link.
    void start();
    /// The reply to one host command line (without its LF), exactly as the server sends it, with
    /// the same effect on the sensor's state (laser on, streaming): the command handling of the
    /// link without a link, for tests and the SCIP fuzz target. Not for use while start()ed.
    std::string reply(const std::string& command_line);
    void stop();  ///< serial: also closes the pty and removes the link
    /// The bound port (valid after start(); 0 on a serial link).
    std::uint16_t port() const;
    /// The tty a driver should open: serial_link ("" over TCP).
    std::string devicePath() const;
    /// Pulls the cable: closes the current client's socket (the server keeps listening).
    /// Serial: the sensor reboots (laser off, streaming stopped); the tty stays.
    void dropConnection();
    /// While refusing, new clients are accepted and closed at once (a sensor still booting);
    /// serial: whatever the host writes is read and ignored.
    void setRefuseClients(bool refuse);
    /// Serial only (no-op over TCP). Unplug: closes the pty master (the driver's reads fail
    /// with EIO) and removes the link; returns once done.
    void closeDevice();
    /// Serial only. Plug back in: a new pty, the link pointed at it. Throws IoError.
    void openDevice();
    bool deviceOpen() const;
    bool clientConnected() const;
    ScipSimulatorStats stats() const;

    /// Beam angles (rad) MRPT's CHokuyoURG reports for steps first..last of `m`:
    /// -aperture/2 + i * aperture/(N-1), aperture = N * 2 pi / ARES.
    static std::vector<double> mrptBeamAngles(const scip::SensorModel& m, std::uint32_t first,
                                              std::uint32_t last);

   private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace rbpf::live
