#include <rbpf/live/DeviceClock.h>

#include <algorithm>
#include <cmath>

namespace rbpf::live {

DeviceClock::DeviceClock(DeviceClockParams params) : p_(params) {}

void DeviceClock::seed(double device_s, double host_s) {
    device_ = device_s;
    offset_ = host_s - device_s;
    seeded_ = true;
    ++restarts_;
}

double DeviceClock::toHost(double device_s, double host_s) {
    if (!seeded_) {
        seed(device_s, host_s);
    } else {
        double step = device_s - last_raw_;
        if (p_.wrap_s > 0.0) {
            // The counter moved by the step nearest to zero modulo the wrap; after a silence
            // of half a wrap or more that step is ambiguous, so the estimate starts again.
            step -= p_.wrap_s * std::floor(step / p_.wrap_s + 0.5);
            if (host_s - last_host_ >= 0.5 * p_.wrap_s) step = std::nan("");
        }
        const double device = device_ + step;
        const double offset = host_s - device;
        const double allowed = offset_ + p_.max_drift * std::max(0.0, host_s - last_host_);
        if (!std::isfinite(offset) || offset < allowed - p_.early_s ||
            offset > allowed + p_.late_s) {
            seed(device_s, host_s);
        } else {
            device_ = device;
            offset_ = std::min(allowed, offset);
        }
    }
    last_raw_ = device_s;
    last_host_ = host_s;
    double t = std::min(device_ + offset_, host_s);
    if (have_out_) t = std::max(t, last_out_);
    have_out_ = true;
    last_out_ = t;
    return t;
}

}  // namespace rbpf::live
