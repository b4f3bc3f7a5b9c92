#pragma once
// A simulated Hokuyo URG on a loopback TCP port, speaking SCIP 2.0 exactly as MRPT 2.5.8's
// CHokuyoURG expects (HARDWARE.md 3.3-3.5): one client at a time, back to accept after a
// disconnect, replies to QT/SCIP2.0/SS/BM/HS/CR/PP/VV/II/MD/ME at once, and streams one MD
// frame per scan period (each frame one write) with a monotonic 24-bit ms timestamp. The
// ranges come from a callback, cast at the beam angles MRPT will assign them (its aperture
// convention, centred on +X), so the scan MRPT builds matches the simulated world exactly.
// Public methods are thread-safe.

#include <rbpf/live/ScipProtocol.h>

#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

namespace rbpf::live {

/// Fills `ranges` (metres, one per angle; <= 0 or beyond the model's DMAX: no return) for beams
/// at `angles` (radians, sensor frame, counter-clockwise), at this instant.
using RangeFunction =
    std::function<void(const std::vector<double>& angles, std::vector<double>& ranges)>;

struct ScipSimulatorOptions {
    std::uint16_t port = 0;  ///< 0: an ephemeral port (see port())
    scip::SensorModel model;
    RangeFunction ranges;  ///< empty: every beam returns 1 m
};

struct ScipSimulatorStats {
    std::uint64_t connections = 0;  ///< clients accepted
    std::uint64_t commands = 0;     ///< command lines received
    std::uint64_t frames = 0;       ///< MD/ME data frames sent
    std::uint64_t unknown = 0;      ///< commands answered 0E
    double last_frame_time = 0.0;   ///< host time the last frame was written (mrpt::Clock, s)
};

class ScipSimulator {
   public:
    explicit ScipSimulator(ScipSimulatorOptions options);
    ~ScipSimulator();
    ScipSimulator(const ScipSimulator&) = delete;
    ScipSimulator& operator=(const ScipSimulator&) = delete;

    /// Binds 127.0.0.1:port and starts the server thread. Throws IoError when it cannot bind.
    void start();
    void stop();
    /// The bound port (valid after start()).
    std::uint16_t port() const;
    /// Pulls the cable: closes the current client's socket (the server keeps listening).
    void dropConnection();
    /// While refusing, new clients are accepted and closed at once (a sensor still booting).
    void setRefuseClients(bool refuse);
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
