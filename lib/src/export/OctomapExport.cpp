#include <rbpf/core/Errors.h>
#include <rbpf/export/OctomapExport.h>
#include <rbpf/map/GridCells.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <ostream>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

// The .bt file is written straight from the grid, without building an octomap::OcTree: a
// tree holding one voxel per free cell of freiburg-campus's 25 million took about 730 MB, while
// the file is a few MB. What is written is the tree OctoMap's writeBinary would write for the
// same voxels (its maximum-likelihood, pruned form; tests/export/OctomapExport_test.cpp builds
// that tree and compares the bytes): in pre-order, two bytes per inner node, two bits per child
// (0 none, 1 free leaf, 2 occupied leaf, 3 inner node) for children 0..7, child i holding the
// upper half in x if bit 0 of i is set, in y for bit 1, in z for bit 2. A node is a leaf when
// every voxel in its cube is known and in the same state (what pruning leaves).

namespace rbpf::exporter {

namespace {

constexpr int kTreeDepth = 16;  // OctoMap's: keys 0 .. 2^16 - 1 on each axis
constexpr int kKeyCount = 1 << kTreeDepth;
constexpr int kKeyOfZero = kKeyCount / 2;  // the key of the voxel with its corner at 0

constexpr std::uint8_t kHasUnknown = 1;
constexpr std::uint8_t kHasFree = 2;
constexpr std::uint8_t kHasOccupied = 4;

enum Code : unsigned { kNone = 0, kFreeLeaf = 1, kOccupiedLeaf = 2, kInner = 3 };

/// OctoMap's key of a coordinate: the voxel index counted from kKeyOfZero.
long keyOf(double coordinate, double resolution) {
    return static_cast<long>(std::floor(coordinate * (1.0 / resolution))) + kKeyOfZero;
}

/// A cell's state by its grey (CellGreys): 0 unknown, 1 free, 2 occupied. A table, not a test
/// per grey: which state comes next along a row is what a branch predictor guesses wrong.
constexpr std::array<std::uint8_t, 256> kStateOfGrey = [] {
    std::array<std::uint8_t, 256> t{};
    t[kGreyFree] = 1;
    t[kGreyOccupied] = 2;
    return t;
}();

/// Which states the map's columns take in each aligned square of keys, for squares of side
/// 2^level, level 0 (one column: the cell's state, two bits each) to kTreeDepth (every key).
/// About 0.6 bytes per cell.
class ColumnStates {
   public:
    ColumnStates(const map::GridCells& grid, const CellGreys& greys, long key_x0, long key_y0) {
        const int width = static_cast<int>(grid.size_x);
        const int height = static_cast<int>(grid.size_y);
        levels_.resize(kTreeDepth + 1);
        levels_[0] = {key_x0, key_y0, width, height, {}};
        cells_.assign((static_cast<std::size_t>(width) * static_cast<std::size_t>(height) + 3) / 4,
                      0);
        // Level 1 is gathered with level 0, cell by cell; a square the grid does not cover
        // whole (on its border) also holds unknown keys.
        Level& squares = levels_[1];
        sizeAbove(levels_[0], squares);
        squares.states.assign(
            static_cast<std::size_t>(squares.width) * static_cast<std::size_t>(squares.height), 0);
        const long dx = key_x0 - 2 * squares.x0, dy = key_y0 - 2 * squares.y0;  // 0 or 1
        std::vector<std::uint8_t> row(static_cast<std::size_t>(width));
        for (int cy = 0; cy < height; ++cy) {
            greys.row(grid, cy, row.data());
            std::uint8_t* square_row = &squares.states[static_cast<std::size_t>((cy + dy) >> 1) *
                                                       static_cast<std::size_t>(squares.width)];
            const std::size_t row_start =
                static_cast<std::size_t>(cy) * static_cast<std::size_t>(width);
            for (int cx = 0; cx < width; ++cx) {
                const unsigned state = kStateOfGrey[row[static_cast<std::size_t>(cx)]];
                const std::size_t i = row_start + static_cast<std::size_t>(cx);
                cells_[i / 4] = static_cast<std::uint8_t>(cells_[i / 4] | (state << (2 * (i % 4))));
                square_row[static_cast<std::size_t>((cx + dx) >> 1)] |=
                    static_cast<std::uint8_t>(1u << state);
            }
        }
        const auto covered = [](long first_key, long keys, long square) {
            return 2 * square >= first_key && 2 * square + 1 < first_key + keys;
        };
        const auto markBorder = [&](int bx, int by) {
            if (!covered(key_x0, width, squares.x0 + bx) ||
                !covered(key_y0, height, squares.y0 + by))
                squares
                    .states[static_cast<std::size_t>(by) * static_cast<std::size_t>(squares.width) +
                            static_cast<std::size_t>(bx)] |= kHasUnknown;
        };
        for (int by = 0; by < squares.height; ++by) {
            markBorder(0, by);
            markBorder(squares.width - 1, by);
        }
        for (int bx = 0; bx < squares.width; ++bx) {
            markBorder(bx, 0);
            markBorder(bx, squares.height - 1);
        }
        for (int level = 2; level <= kTreeDepth; ++level) {
            Level& l = levels_[static_cast<std::size_t>(level)];
            sizeAbove(levels_[static_cast<std::size_t>(level - 1)], l);
            l.states.resize(static_cast<std::size_t>(l.width) * static_cast<std::size_t>(l.height));
            for (int by = 0; by < l.height; ++by)
                for (int bx = 0; bx < l.width; ++bx) {
                    const long x = (l.x0 + bx) * 2;
                    const long y = (l.y0 + by) * 2;
                    l.states[static_cast<std::size_t>(by) * static_cast<std::size_t>(l.width) +
                             static_cast<std::size_t>(bx)] =
                        static_cast<std::uint8_t>(at(level - 1, x, y) | at(level - 1, x + 1, y) |
                                                  at(level - 1, x, y + 1) |
                                                  at(level - 1, x + 1, y + 1));
                }
        }
    }

    /// The states in the square of side 2^level whose smallest keys are (kx, ky).
    std::uint8_t of(int level, long kx, long ky) const {
        return at(level, kx >> level, ky >> level);
    }

   private:
    struct Level {
        long x0 = 0, y0 = 0;  // the first square's index on each axis
        int width = 0, height = 0;
        std::vector<std::uint8_t> states;  // levels 1 and up
    };

    // Where the squares of the level above `below` lie: each holds 2 x 2 of below's.
    static void sizeAbove(const Level& below, Level& l) {
        l.x0 = below.x0 >> 1;
        l.y0 = below.y0 >> 1;
        l.width = static_cast<int>(((below.x0 + below.width - 1) >> 1) - l.x0 + 1);
        l.height = static_cast<int>(((below.y0 + below.height - 1) >> 1) - l.y0 + 1);
    }

    // The states of square (bx, by) of `level`, in squares of that level.
    std::uint8_t at(int level, long bx, long by) const {
        const Level& l = levels_[static_cast<std::size_t>(level)];
        const long ix = bx - l.x0;
        const long iy = by - l.y0;
        if (ix < 0 || iy < 0 || ix >= l.width || iy >= l.height) return kHasUnknown;
        const std::size_t i = static_cast<std::size_t>(iy) * static_cast<std::size_t>(l.width) +
                              static_cast<std::size_t>(ix);
        if (level > 0) return l.states[i];
        return static_cast<std::uint8_t>(1u << ((cells_[i / 4] >> (2 * (i % 4))) & 3u));
    }

    std::vector<Level> levels_;
    std::vector<std::uint8_t> cells_;  // level 0: 0 unknown, 1 free, 2 occupied
};

/// The tree's nodes in OctoMap's binary order, from the column states: a free column is one
/// free voxel at key z_floor, an occupied one `layers` occupied voxels from z_floor up.
class TreeWriter {
   public:
    TreeWriter(const ColumnStates& columns, long z_floor, long layers)
        : columns_(columns), z_floor_(z_floor), z_top_(z_floor + layers) {}

    /// The tree's nodes, two bytes per inner node, appended to `bytes`; returns the number of
    /// nodes, the root included (0 when nothing is known).
    std::size_t write(std::string& bytes) {
        return code(kTreeDepth, {0, 0, 0}) == kNone ? 0 : 1 + walk(bytes, kTreeDepth, {0, 0, 0});
    }

   private:
    struct Corner {
        long x, y, z;  ///< a node's smallest keys
    };

    // Child i of the node of side 2^level at c: the upper half in x for bit 0 of i, y bit 1, z
    // bit 2.
    static Corner child(const Corner& c, int level, unsigned i) {
        const long half = 1L << (level - 1);
        return {c.x + (i & 1) * half, c.y + ((i >> 1) & 1) * half, c.z + ((i >> 2) & 1) * half};
    }

    // The node of side 2^level at c.
    Code code(int level, const Corner& c) const {
        return code(level, c, columns_.of(level, c.x, c.y));
    }

    // The node of side 2^level at c, whose columns take `states`.
    Code code(int level, const Corner& c, std::uint8_t states) const {
        const long side = 1L << level;
        const bool floor = c.z <= z_floor_ && z_floor_ < c.z + side;
        const long upper = std::max(0L, std::min(c.z + side, z_top_) - std::max(c.z, z_floor_ + 1));
        bool unknown = side - (floor ? 1 : 0) - upper > 0;  // layers no column reaches
        bool free = false;
        bool occupied = false;
        if (floor) {
            unknown = unknown || (states & kHasUnknown);
            free = states & kHasFree;
            occupied = states & kHasOccupied;
        }
        if (upper > 0) {
            unknown = unknown || (states & (kHasUnknown | kHasFree));
            occupied = occupied || (states & kHasOccupied);
        }
        if (!free && !occupied) return kNone;
        if (!unknown && free != occupied) return free ? kFreeLeaf : kOccupiedLeaf;
        return kInner;
    }

    // The inner node of side 2^level at c, in pre-order: its two bytes and its inner children's,
    // appended to `out`. Returns the number of nodes below it.
    std::size_t walk(std::string& out, int level, const Corner& c) {
        // Children i and i + 4 stand on the same columns (bit 2 of i is z).
        std::uint8_t states[4];
        for (unsigned i = 0; i < 4; ++i) {
            const Corner corner = child(c, level, i);
            states[i] = columns_.of(level - 1, corner.x, corner.y);
        }
        Code codes[8];
        unsigned bits = 0;
        for (unsigned i = 0; i < 8; ++i) {
            codes[i] = code(level - 1, child(c, level, i), states[i & 3]);
            bits |= static_cast<unsigned>(codes[i]) << (2 * i);
        }
        out.push_back(static_cast<char>(bits & 0xffU));
        out.push_back(static_cast<char>(bits >> 8));
        std::size_t nodes = 0;
        for (unsigned i = 0; i < 8; ++i) {
            if (codes[i] != kNone) ++nodes;
            if (codes[i] != kInner) continue;
            const std::uint8_t s = states[i & 3];
            nodes += s == kHasFree || s == kHasOccupied
                         ? uniform(out, level - 1, child(c, level, i), s)
                         : walk(out, level - 1, child(c, level, i));
        }
        return nodes;
    }

    // walk() for an inner node whose columns are all in one state, `states`: its nodes depend
    // on its level, its height and that state alone, not on where it stands, so they are
    // walked once and copied after (docs/PERFORMANCE.md, change 29).
    std::size_t uniform(std::string& out, int level, const Corner& c, std::uint8_t states) {
        const std::uint64_t key = (static_cast<std::uint64_t>(level) << 40) |
                                  (static_cast<std::uint64_t>(c.z) << 8) | states;
        auto found = uniform_.find(key);
        if (found == uniform_.end()) {
            std::string bytes;
            const std::size_t nodes = walk(bytes, level, c);
            found = uniform_.emplace(key, std::make_pair(std::move(bytes), nodes)).first;
        }
        out += found->second.first;
        return found->second.second;
    }

    const ColumnStates& columns_;
    long z_floor_, z_top_;
    /// uniform()'s subtrees by level, height and state: their bytes and their node count.
    std::unordered_map<std::uint64_t, std::pair<std::string, std::size_t>> uniform_;
};

}  // namespace

void writeOctomap(const map::GridCells& grid, const std::string& path,
                  const OctomapParams& params) {
    if (!(params.column_height > 0.0) || !std::isfinite(params.column_height))
        throw ConfigError("output.octomap_height: must be a positive number of metres");
    // The images' classification, so map.png and map.bt agree cell for cell.
    const CellGreys greys(params.thresholds);
    const double res = static_cast<double>(grid.resolution);
    const double layers_wanted = std::max(1.0, std::round(params.column_height / res));
    if (layers_wanted > kKeyCount / 2)
        throw ConfigError("output.octomap_height: " + std::to_string(params.column_height) +
                          " m is more voxels of " + std::to_string(res) +
                          " m than an OctoMap holds above the floor");
    const long layers = static_cast<long>(layers_wanted);
    // Voxel centres at cell centres in x and y and at (k + 0.5) * res in z keep every point inside
    // its own voxel; one voxel per cell, keys counted from the first cell's.
    const long kx0 = keyOf(static_cast<double>(grid.idx2x(0)), res);
    const long ky0 = keyOf(static_cast<double>(grid.idx2y(0)), res);
    if (kx0 < 0 || ky0 < 0 || kx0 + static_cast<long>(grid.size_x) > kKeyCount ||
        ky0 + static_cast<long>(grid.size_y) > kKeyCount)
        throw IoError::at(path, 0,
                          "the map reaches farther from the origin than an OctoMap holds at " +
                              std::to_string(res) + " m (" + std::to_string(kKeyOfZero) +
                              " voxels either side)");
    const ColumnStates columns(grid, greys, kx0, ky0);
    TreeWriter tree(columns, keyOf(0.5 * res, res), layers);

    // The node count comes before the nodes: the tree is walked once into memory (the size of
    // the file's data, a few MB for freiburg-campus) and written after the header.
    std::string nodes;
    const std::size_t count = tree.write(nodes);
    std::ofstream out(path, std::ios::binary);
    if (!out) throw IoError::at(path, 0, "cannot write file");
    // OctoMap's header; its reader wants the first line as it is.
    out << "# Octomap OcTree binary file\n"
           "# (feel free to add / change comments, but leave the first line as it is!)\n#\n"
           "id OcTree\n"
        << "size " << count << "\n"
        << "res " << res << "\n"
        << "data\n";
    out.write(nodes.data(), static_cast<std::streamsize>(nodes.size()));
    if (!out.flush()) throw IoError::at(path, 0, "write failed");
}

}  // namespace rbpf::exporter
