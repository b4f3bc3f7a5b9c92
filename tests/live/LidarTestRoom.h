#pragma once

// The world the lidar simulator tests ray-cast: a 4 x 3 m room with a pillar; the sensor
// stands at (kSensorX, kSensorY) facing +x.

#include <rbpf/sim/World.h>

namespace rbpf::live::test {

inline rbpf::sim::World lidarTestRoom() {
    rbpf::sim::World w(80, 60, 0.05);
    w.fillBox(0, 0, 4, 0.1, true);
    w.fillBox(0, 2.9, 4, 3, true);
    w.fillBox(0, 0, 0.1, 3, true);
    w.fillBox(3.9, 0, 4, 3, true);
    w.fillBox(2.5, 1.5, 2.8, 1.8, true);
    return w;
}

constexpr double kSensorX = 1.5, kSensorY = 1.2;

}  // namespace rbpf::live::test
