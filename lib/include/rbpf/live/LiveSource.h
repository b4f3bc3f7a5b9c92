#pragma once
// The live io::Source: Steps from a Kobuki odometry stream and a lidar stream. A recorder
// thread drains both devices every few milliseconds, pairs each scan with the odometry
// interpolated to its time (io::OdometryInterpolator; both streams carry host receive times,
// so no clock offset is estimated), appends the Step to a rawlog and flushes it before queueing
// it for next(): a slow engine, a crash or a pulled cable loses nothing already received.
// A scan waits for odometry at or after its time for at most `max_pending_scans` newer scans
// (then it takes the last odometry). Devices are owned by the caller and keep reconnecting on
// their own; their status shows in stats(). progress() is negative (unknown).

#include <rbpf/io/Source.h>
#include <rbpf/live/KobukiDriver.h>
#include <rbpf/live/LidarDevice.h>
#include <rbpf/mrpt/RawlogWriter.h>

#include <cstdint>
#include <memory>
#include <optional>
#include <string>

namespace rbpf::live {

struct LiveSourceOptions {
    io::SourceOptions source;
    std::string rawlog_path;  ///< empty: no recording
    io::RawlogLayout layout = io::RawlogLayout::Observations;
    std::size_t max_pending_scans = 5;  ///< about 0.5 s at 10 Hz
    double poll_period_s = 0.005;
    double stop_grace_s = 0.1;  ///< after requestStop(), odometry is still read this long
};

struct LiveSourceStats {
    std::uint64_t scans_received = 0;  ///< scans taken from the lidar
    std::uint64_t odometry_samples = 0;
    std::uint64_t steps_produced = 0;  ///< Steps out of the interpolator
    std::uint64_t steps_recorded = 0;  ///< Steps written and flushed to the rawlog
    std::uint64_t steps_without_odometry = 0;
    std::uint64_t steps_delivered = 0;   ///< Steps returned by next()
    double last_record_latency_s = 0.0;  ///< scan arrival -> rawlog flushed, last step
};

class LiveSource : public io::Source {
   public:
    /// `base` and `lidar` must outlive the source; they may be started before or after.
    /// Opens the rawlog (IoError naming it when it cannot be created).
    LiveSource(KobukiDriver& base, LidarDevice& lidar, LiveSourceOptions options);
    ~LiveSource() override;

    /// Starts the recorder thread.
    void start();
    /// No new scans are taken after this; next() returns what was received, then nullopt.
    /// Thread-safe (call it from any thread, e.g. on SIGINT or at the end of the duration).
    void requestStop();
    bool stopRequested() const;

    /// Blocks until a Step is ready or the session has ended (nullopt). Rethrows a recorder
    /// failure (e.g. IoError writing the rawlog).
    std::optional<io::Step> next() override;
    double progress() const override { return -1.0; }
    std::string name() const override;

    LiveSourceStats stats() const;

   private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace rbpf::live
