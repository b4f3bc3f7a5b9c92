#pragma once

// The recovery check of the lidar simulator tests: after a drop, the device reconnects and
// delivers scans again.

#include <rbpf/live/LidarDevice.h>

#include <gtest/gtest.h>

#include <string>

namespace rbpf::live::test {

/// Waits up to 6 s for `lidar` to reconnect at least once and deliver 5 scans more than it had
/// in `before`; the failure message carries the device's counters and last error.
inline ::testing::AssertionResult reconnectsWithNewScans(LidarDevice& lidar,
                                                         const LidarDeviceStatus& before) {
    if (lidar.waitUntil(
            [&](const LidarDeviceStatus& s) {
                return s.reconnects >= 1 && s.scans >= before.scans + 5;
            },
            6.0))
        return ::testing::AssertionSuccess();
    const LidarDeviceStatus s = lidar.status();
    return ::testing::AssertionFailure()
           << "lost " << s.lost_count << ", reconnects " << s.reconnects << ", scans " << s.scans
           << ": " << s.last_error;
}

}  // namespace rbpf::live::test
