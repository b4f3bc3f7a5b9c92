#pragma once

// The driver's side of a simulated Kobuki in the live tests: its parameters and the wait for the
// link.

#include <rbpf/live/KobukiDriver.h>
#include <rbpf/live/SimulatedKobuki.h>

namespace rbpf::live::test {

inline KobukiDriverParams paramsFor(const SimulatedKobuki& sim) {
    KobukiDriverParams p;
    p.port = sim.devicePath();
    return p;
}

inline bool connected(const KobukiDriver& d, double timeout_s = 3.0) {
    return d.waitUntil([](const KobukiDriverStatus& s) { return s.link == LinkStatus::Connected; },
                       timeout_s);
}

}  // namespace rbpf::live::test
