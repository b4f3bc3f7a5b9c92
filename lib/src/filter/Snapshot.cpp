#include <rbpf/filter/Snapshot.h>

#include <rbpf/map/TiledGrid.h>

#include <mrpt/maps/COccupancyGridMap2D.h>

namespace rbpf::filter {

std::shared_ptr<const mrpt::maps::COccupancyGridMap2D> mapOf(const Snapshot& snapshot) {
    if (snapshot.map || !snapshot.grid) return snapshot.map;
    return snapshot.grid->toMrpt();
}

}  // namespace rbpf::filter
