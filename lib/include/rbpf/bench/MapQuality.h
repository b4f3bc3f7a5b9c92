#pragma once

#include <rbpf/core/Pose2.h>

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace rbpf::bench {

enum class Cell : std::uint8_t { Free, Occupied, Unknown };

/// A trinary occupancy grid in map_server layout: row 0 is the largest y, column 0 the smallest
/// x; the lower-left corner of the lower-left cell is at (origin_x, origin_y) (metres).
struct TrinaryMap {
    int width = 0;
    int height = 0;
    double resolution = 0.05;  ///< m per cell
    double origin_x = 0.0;
    double origin_y = 0.0;
    std::vector<Cell> cells;  ///< row-major, width * height
    Cell at(int row, int col) const {
        return cells[static_cast<std::size_t>(row) * static_cast<std::size_t>(width) +
                     static_cast<std::size_t>(col)];
    }
};

/// Reads a map_server YAML (image, resolution, origin, negate, occupied_thresh, free_thresh) and
/// its image (PGM or PNG, grey). Throws IoError naming the file for unreadable or malformed input.
TrinaryMap readMapYaml(const std::string& yaml_path);

/// Map quality of an estimated map against the ground-truth map (docs/results/README.md):
/// the centre of every occupied estimated cell is moved into the ground-truth frame by
/// `alignment` (the ATE alignment of the trajectories: reference ~ alignment (+) estimate) and
/// dropped into the ground-truth cell it falls in. Precision: share of estimated occupied cells
/// within `tolerance_cells` (Chebyshev distance) of a ground-truth occupied cell. Recall: share
/// of ground-truth occupied cells within `tolerance_cells` of a moved estimated occupied cell.
/// False-occupied rate: share of ground-truth free cells farther than `tolerance_cells` from any
/// ground-truth occupied cell that receive a moved estimated occupied cell. Moved cells outside
/// the ground-truth grid count as unmatched for precision. NaN when a denominator is 0.
struct MapQuality {
    double precision = 0.0;
    double recall = 0.0;
    double f1 = 0.0;  ///< harmonic mean of precision and recall
    double false_occupied_rate = 0.0;
    std::size_t estimated_occupied = 0;
    std::size_t truth_occupied = 0;
};

MapQuality compareMaps(const TrinaryMap& estimate, const TrinaryMap& truth,
                       const Pose2& alignment = {}, int tolerance_cells = 1);

}  // namespace rbpf::bench
