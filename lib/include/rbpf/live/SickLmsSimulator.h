#pragma once
// A simulated SICK LMS1xx on a loopback TCP port, speaking CoLa-A as MRPT 2.5.8's CLMS100Eth
// expects (HARDWARE.md 2.3): one client at a time, back to accept after a disconnect; answers
// SetAccessMode, mLMPsetscancfg (which sets the beam count), LMDscandatacfg, LMCstartmeas,
// LMCstopmeas, STlms (7 = ready once measuring), Run, and LMDscandata: "sRN" gets one scan at
// once, "sEN LMDscandata 1" streams "sSN" scans every scan period. Unknown telegrams get
// "sFA 2"; bytes outside STX..ETX are skipped. Ranges come from a callback, cast at the beam
// angles CLMS100Eth will assign (mrptBeamAngles), so the scan MRPT builds matches the world.
// Public methods are thread-safe.

#include <rbpf/live/ColaProtocol.h>
#include <rbpf/live/ScipSimulator.h>  // RangeFunction

#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

namespace rbpf::live {

struct SickLmsSimulatorOptions {
    std::uint16_t port = 0;   ///< 0: an ephemeral port (see port())
    cola::ScanConfig config;  ///< until the client sends mLMPsetscancfg
    double max_range = 20.0;  ///< m; returns beyond it (or <= 0, non-finite) are sent as 0
    /// CLMS100Eth reads every start-up reply as readAsync(100 bytes, 1 s between bytes), so a
    /// real short reply costs it a second each. > 0: pad command replies (not scans) with
    /// spaces inside the frame to this many bytes; 100 makes MRPT's start-up instant.
    std::size_t reply_pad_bytes = 0;
    RangeFunction ranges;  ///< empty: every beam returns 1 m
};

struct SickLmsSimulatorStats {
    std::uint64_t connections = 0;    ///< clients accepted
    std::uint64_t telegrams = 0;      ///< framed telegrams received
    std::uint64_t scans = 0;          ///< LMDscandata telegrams sent
    std::uint64_t unknown = 0;        ///< telegrams answered sFA
    std::uint64_t garbage_bytes = 0;  ///< bytes outside STX..ETX frames
    bool measuring = false;           ///< LMCstartmeas received on the current connection
    std::size_t beams = 0;            ///< beams per scan of the current configuration
    double last_scan_time = 0.0;      ///< host time the last scan was written (mrpt::Clock, s)
};

class SickLmsSimulator {
   public:
    explicit SickLmsSimulator(SickLmsSimulatorOptions options);
    ~SickLmsSimulator();
    SickLmsSimulator(const SickLmsSimulator&) = delete;
    SickLmsSimulator& operator=(const SickLmsSimulator&) = delete;

    /// Binds 127.0.0.1:port and starts the server thread. Throws IoError when it cannot bind.
    void start();
    void stop();
    std::uint16_t port() const;  ///< the bound port (valid after start())
    /// Pulls the cable: closes the current client's socket (the server keeps listening).
    void dropConnection();
    bool clientConnected() const;
    SickLmsSimulatorStats stats() const;

    /// The angles (rad) CLMS100Eth gives beams 0..n-1: it fixes the aperture at 270 deg
    /// (4.712385 rad) and rightToLeft = false, so beam i is at +A/2 - i * A / (n - 1).
    static std::vector<double> mrptBeamAngles(std::size_t n);

   private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace rbpf::live
