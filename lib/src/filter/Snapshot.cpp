#include <rbpf/filter/Snapshot.h>

#include <rbpf/map/TiledGrid.h>

namespace rbpf::filter {

std::shared_ptr<const map::GridCells> mapOf(const Snapshot& snapshot) {
    if (snapshot.map || !snapshot.grid) return snapshot.map;
    return std::make_shared<const map::GridCells>(snapshot.grid->toCells());
}

}  // namespace rbpf::filter
