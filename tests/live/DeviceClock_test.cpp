// DeviceClock without any I/O: readings made on a device clock at 50 Hz arrive late and in
// batches; their host-time stamps must be the capture times, through counter wrap, clock drift
// and a device that reboots.
#include <rbpf/live/DeviceClock.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <random>

using rbpf::live::DeviceClock;
using rbpf::live::DeviceClockParams;

namespace {

// Capture times k * 20 ms; delivered in batches every `batch_s` (a USB adapter's latency
// timer, a busy machine), 0.2-0.8 ms after the batch closes, in order. The batch period is not a
// multiple of 20 ms, so now and then a reading is made just before a batch closes: the one that
// comes straight through and pins the offset. `device(t)` is the device's stamp of a reading
// made at host time t. Returns the worst stamp error over readings made after `settle_s`, and
// checks every stamp is at or before its arrival and never before the previous stamp.
struct Delivery {
    double worst_stamp_error = 0.0;    // |stamp - capture|
    double worst_arrival_delay = 0.0;  // arrival - capture: what host stamping would give
};

template <class DeviceTime>
Delivery deliver(DeviceClock& clock, double seconds, double batch_s, DeviceTime device,
                 double settle_s = 5.0) {
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> jitter(0.0002, 0.0008);
    Delivery r;
    double last = -1e300, last_arrival = -1e300;
    for (int k = 0; k * 0.02 < seconds; ++k) {
        const double made = 0.02 * k;
        const double arrival =
            std::max(batch_s * std::ceil(made / batch_s) + jitter(rng), last_arrival + 1e-6);
        last_arrival = arrival;
        const double stamp = clock.toHost(device(made), arrival);
        EXPECT_LE(stamp, arrival) << "reading " << k;
        EXPECT_GE(stamp, last) << "reading " << k;
        last = stamp;
        if (made < settle_s) continue;
        r.worst_stamp_error = std::max(r.worst_stamp_error, std::fabs(stamp - made));
        r.worst_arrival_delay = std::max(r.worst_arrival_delay, arrival - made);
    }
    return r;
}

}  // namespace

TEST(DeviceClock, BatchedArrivalsAreStampedWhenTheReadingsWereMade) {
    DeviceClock clock;
    // A device clock 1234.5 s behind the host's.
    const Delivery r = deliver(clock, 20.0, 0.153, [](double t) { return t - 1234.5; });
    std::printf("worst stamp error %.2f ms; arrival delays up to %.1f ms\n",
                1000.0 * r.worst_stamp_error, 1000.0 * r.worst_arrival_delay);
    EXPECT_GT(r.worst_arrival_delay, 0.14);  // receive times would be this far off
    EXPECT_LT(r.worst_stamp_error, 0.003);
    EXPECT_EQ(clock.restarts(), 1u);
}

TEST(DeviceClock, KobukiMillisecondCounterWrapsWithoutAJump) {
    DeviceClockParams p;
    p.wrap_s = 65.536;
    DeviceClock clock(p);
    // The base's u16 ms counter starts at 65400 ms: it wraps after 136 ms, and again at 65.67 s.
    const auto counter = [](double t) {
        const auto ms = static_cast<std::uint64_t>(std::llround(t * 1000.0)) + 65400u;
        return static_cast<double>(static_cast<std::uint16_t>(ms)) / 1000.0;
    };
    const Delivery r = deliver(clock, 70.0, 0.097, counter);
    EXPECT_LT(r.worst_stamp_error, 0.003);
    EXPECT_EQ(clock.restarts(), 1u);
}

TEST(DeviceClock, DeviceClocksRunningSlowOrFastAreFollowed) {
    for (const double rate : {1.0 - 1e-4, 1.0 + 1e-4}) {
        DeviceClock clock;
        const Delivery r = deliver(clock, 120.0, 0.153, [&](double t) { return rate * t + 50.0; });
        // 100 ppm either way (crystals do better): a slow clock is followed at max_drift, a
        // fast one at each reading that comes straight through (one in 3 s here).
        std::printf("rate %.4f: worst stamp error %.2f ms\n", rate, 1000.0 * r.worst_stamp_error);
        EXPECT_LT(r.worst_stamp_error, 0.003) << "rate " << rate;
        EXPECT_EQ(clock.restarts(), 1u) << "rate " << rate;
    }
}

TEST(DeviceClock, ARebootedDeviceStartsTheEstimateAgain) {
    DeviceClock clock;
    // The device reboots at 30 s: its clock restarts from 0.
    const auto device = [](double t) { return t < 30.0 ? t + 1000.0 : t - 30.0; };
    const Delivery r = deliver(clock, 60.0, 0.153, device, 0.5);
    EXPECT_EQ(clock.restarts(), 2u);
    // Only the batch that arrived first after the reboot is stamped late.
    EXPECT_LT(r.worst_stamp_error, 0.16);
    DeviceClock again;
    const Delivery after = deliver(again, 60.0, 0.153, device, 35.0);
    EXPECT_LT(after.worst_stamp_error, 0.003);

    // A silence of more than half the wrap leaves the counter ambiguous: start again.
    DeviceClockParams p;
    p.wrap_s = 65.536;
    DeviceClock wrapped(p);
    wrapped.toHost(1.0, 2.0);
    wrapped.toHost(1.02, 2.02);
    EXPECT_EQ(wrapped.restarts(), 1u);
    EXPECT_DOUBLE_EQ(wrapped.toHost(5.0, 42.0), 42.0);
    EXPECT_EQ(wrapped.restarts(), 2u);
    wrapped.reset();
    EXPECT_DOUBLE_EQ(wrapped.toHost(5.02, 42.5), 42.5);
    EXPECT_EQ(wrapped.restarts(), 3u);
}
