#pragma once
// The host time at which a device made a reading, from the device's own timestamp. Host
// receive times are late by whatever held the data up (a busy machine, a USB adapter's latency
// timer, a congested link) and by different amounts for the base and the lidar, so odometry
// interpolated to a scan's receive time is not the pose the scan was taken from. The device's
// clock does not care: the offset host - device is estimated as the smallest one seen (the
// reading that came through fastest), allowed to rise by max_drift s per s so a device clock
// running slow is followed. An offset far outside the estimate (a device that rebooted, a
// counter that jumped, a stall of many seconds) starts the estimate again.

#include <cstdint>

namespace rbpf::live {

struct DeviceClockParams {
    double wrap_s = 0.0;  ///< the device counter wraps after this (Kobuki: 65.536 s); 0: never
    double max_drift =
        2e-4;  ///< s per s the device clock may run slower than the host's (crystals: < 1e-4)
    double early_s = 0.5;  ///< an offset this far below the estimate: the device clock jumped
    double late_s = 5.0;   ///< an offset this far above it: a reboot or a long stall
};

class DeviceClock {
   public:
    explicit DeviceClock(DeviceClockParams params = {});

    /// Host time (s) at which the reading the device stamped `device_s` was made, given it
    /// arrived at `host_s`. Never later than `host_s`, never earlier than the previous result.
    double toHost(double device_s, double host_s);
    /// Forget the estimate (a reconnected device may have a new clock).
    void reset() { seeded_ = false; }
    /// How often the estimate started again (the first reading included).
    std::uint64_t restarts() const { return restarts_; }

   private:
    void seed(double device_s, double host_s);

    DeviceClockParams p_;
    bool seeded_ = false;
    bool have_out_ = false;
    double last_raw_ = 0.0, device_ = 0.0, last_host_ = 0.0, offset_ = 0.0, last_out_ = 0.0;
    std::uint64_t restarts_ = 0;
};

}  // namespace rbpf::live
