#pragma once

#include <rbpf/core/Pose2.h>
#include <rbpf/map/GridCells.h>

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

namespace rbpf::map {

/// Log-odds increments of the inverse sensor model, in natural-log units.
struct OccupancyUpdate {
    double hit = 0.85;   ///< added at a beam endpoint (p = 0.7)
    double miss = -0.2;  ///< added to every cell a beam crosses (p = 0.45; bench/intel-tune.yaml)
    double clamp = 3.5;  ///< cells saturate at +-clamp
};

/// A copy-on-write occupancy grid of log-odds cells in 32x32 tiles. Copying a grid copies tile
/// pointers only; writing a shared tile clones just that tile. Cell (cx, cy) covers
/// [cx*res, (cx+1)*res) x [cy*res, (cy+1)*res) in the world frame (metres). The grid grows as
/// cells are written; unwritten cells read as log-odds 0 (p = 0.5). Not thread-safe for one
/// object; distinct grids sharing tiles may be written from different threads.
class TiledGrid {
   public:
    static constexpr int kTileBits = 5;
    static constexpr int kTileSize = 1 << kTileBits;  ///< cells per tile side
    /// Log-odds are stored as int16 in units of 1/kScale.
    static constexpr double kScale = 1000.0;

    struct Tile {
        /// Unused: tiles are made by std::make_shared, which puts the reference counts just
        /// before the tile, and those counts are written whenever a particle copy takes or drops
        /// the tile. These bytes keep the counts off the cache lines of the cells, which other
        /// threads are reading meanwhile (docs/PERFORMANCE.md, "False sharing").
        std::array<std::uint8_t, 48> counts_apart{};
        std::array<std::int16_t, kTileSize * kTileSize> cells{};
        /// Bit x of occupied[y]: cell (x, y) of the tile is occupied (log-odds > 0). Kept by
        /// set(), so the likelihood field tests a row of 32 cells with one load.
        std::array<std::uint32_t, kTileSize> occupied{};

        /// Writes cell `i` (index()) and its occupied bit.
        void set(int i, std::int16_t v) {
            cells[static_cast<std::size_t>(i)] = v;
            std::uint32_t& row = occupied[static_cast<std::size_t>(i >> kTileBits)];
            const std::uint32_t bit = 1u << (i & (kTileSize - 1));
            row = v > 0 ? (row | bit) : (row & ~bit);
        }
        /// Makes `occupied` that of `cells` (after the cells were filled directly).
        void rebuildOccupied();
    };
    // With the 16 bytes of counts before it, a tile's cells start a cache line of 64 bytes or
    // more after the line the counts lie on begins.
    static_assert(sizeof(Tile::counts_apart) + 16 >= 64);

    /// A grid that would grow wider or taller than `max_extent` metres (<= 0: no limit) throws
    /// RuntimeError instead, before allocating.
    explicit TiledGrid(double resolution = 0.05, double max_extent = 0.0);
    TiledGrid(const TiledGrid&) = default;
    TiledGrid& operator=(const TiledGrid&) = default;
    /// A grid moved from is left empty (with a content id of its own), readable and writable.
    TiledGrid(TiledGrid&& other) noexcept;
    TiledGrid& operator=(TiledGrid&& other) noexcept;

    double resolution() const { return resolution_; }
    /// Grids with the same content id hold the same cells: a copy keeps its source's id, every
    /// write gives the grid a new one (unique in the process). Lets readers cache what they
    /// computed from a grid's cells (LikelihoodField).
    std::uint64_t contentId() const { return content_id_; }
    int cellX(double x) const { return floorToInt(x * inv_resolution_); }
    int cellY(double y) const { return floorToInt(y * inv_resolution_); }
    /// static_cast<int>(std::floor(v)) for v within int's range, without the call or the long
    /// sequence std::floor takes on baseline x86-64 (no SSE4.1): the likelihood's hottest line.
    static int floorToInt(double v) {
        const int t = static_cast<int>(v);  // towards zero
        return t - (v < static_cast<double>(t) ? 1 : 0);
    }

    /// Raw stored log-odds of a cell (units of 1/kScale); 0 when unknown.
    std::int16_t raw(int cx, int cy) const {
        const Tile* t = tileOf(cx, cy);
        return t ? t->cells[index(cx, cy)] : std::int16_t{0};
    }
    double logOdds(int cx, int cy) const { return raw(cx, cy) / kScale; }
    /// p(occ) > 0.5, the test of E2.
    bool occupied(int cx, int cy) const { return raw(cx, cy) > 0; }

    /// Adds `delta` log-odds to a cell, clamped to +-clamp; grows the grid as needed.
    void addLogOdds(int cx, int cy, double delta, double clamp);

    /// Inserts a scan taken at robot pose `robot`: ray casting from the sensor, free cells along
    /// each beam, occupied at the endpoint. Beams with no return, or longer than
    /// `max_usable_range`, mark free space only, up to min(range, max_usable_range).
    /// `ranges`/`valid` as in io::Scan; `angles` are sensor-frame beam angles.
    void insertScan(const Pose2& robot, const Pose2& sensor_on_robot,
                    const std::vector<float>& ranges, const std::vector<unsigned char>& valid,
                    double angle_min, double angle_increment, double max_usable_range,
                    double sensor_max_range, const OccupancyUpdate& update);

    /// Cell bounds of the explored (allocated) tiles: [min, max) in cells. False when empty.
    bool bounds(int& cx_min, int& cy_min, int& cx_max, int& cy_max) const;

    /// Tiles allocated in this grid.
    std::size_t tileCount() const;
    /// Bytes of this grid alone (tiles plus the tile index).
    std::size_t bytes() const;
    /// Bytes of a set of grids, each tile shared between them counted once.
    static std::size_t sharedBytes(const std::vector<const TiledGrid*>& grids);
    /// Whether this grid and `other` hold the very same tile object for cell (cx, cy).
    bool sharesTileWith(const TiledGrid& other, int cx, int cy) const;

    /// Where the tile index lies (tile coordinates of its first slot, its size in tiles) and
    /// what it holds: the form a session file stores grids in (filter/ParticleSetCodec.h).
    struct Layout {
        int tx0 = 0, ty0 = 0, ntx = 0, nty = 0;
    };
    Layout layout() const { return {tx0_, ty0_, ntx_, nty_}; }
    /// The index's tiles, row-major over layout(); nullptr: unknown.
    const std::vector<std::shared_ptr<const Tile>>& tiles() const { return tiles_; }
    double maxExtent() const { return max_extent_; }
    /// A grid holding `tiles` (row-major over `layout`, ntx * nty of them), shared as given.
    /// RuntimeError when their count does not match the layout.
    static TiledGrid fromTiles(double resolution, double max_extent, const Layout& layout,
                               std::vector<std::shared_ptr<const Tile>> tiles);

    /// The value of MRPT's cell a raw cell becomes in toCells().
    static GridCells::Cell cellValue(std::int16_t raw);

    /// The explored area as MRPT's grid holds it, at the same resolution (cells unknown stay
    /// p = 0.5).
    GridCells toCells() const;

    /// Tile lookup by cell, nullptr when unallocated (for fast read loops).
    const Tile* tileOf(int cx, int cy) const {
        const std::ptrdiff_t i = slotOf(cx, cy);
        return i < 0 ? nullptr : tiles_[static_cast<std::size_t>(i)].get();
    }
    static int index(int cx, int cy) {
        return ((cy & (kTileSize - 1)) << kTileBits) | (cx & (kTileSize - 1));
    }

   private:
    /// Index in tiles_ of the tile holding cell (cx, cy); -1 outside the index.
    std::ptrdiff_t slotOf(int cx, int cy) const {
        const int tx = (cx >> kTileBits) - tx0_, ty = (cy >> kTileBits) - ty0_;
        if (static_cast<unsigned>(tx) >= static_cast<unsigned>(ntx_) ||
            static_cast<unsigned>(ty) >= static_cast<unsigned>(nty_))
            return -1;
        return static_cast<std::ptrdiff_t>(ty) * ntx_ + tx;
    }
    /// Makes the tile index cover tiles [tx_min, tx_max] x [ty_min, ty_max].
    void reserveTiles(int tx_min, int ty_min, int tx_max, int ty_max);
    /// The writable tile holding (cx, cy), which must lie inside the index: allocates an
    /// unknown tile or clones a shared one.
    Tile& writableTile(int cx, int cy);
    /// The ray from cell (x0, y0) to (x1, y1): miss added to every cell before the end, hit (or
    /// miss, without mark_end) to the end cell. Every cell lies inside the index.
    void castRay(int x0, int y0, int x1, int y1, bool mark_end, std::int16_t miss, std::int16_t hit,
                 std::int16_t clamp);
    /// castRay's walk along x (XMajor: |x1 - x0| >= |y1 - y0|) or along y.
    template <bool XMajor>
    void walkRay(int x0, int y0, int x1, int y1, bool mark_end, std::int16_t miss, std::int16_t hit,
                 std::int16_t clamp);

    /// Throws RuntimeError when a grid spanning cells [x0, x1] x [y0, y1] exceeds max_extent_.
    void checkExtent(double x0, double y0, double x1, double y1) const;

    /// A content id never used before.
    static std::uint64_t newContentId();

    double resolution_;
    double inv_resolution_;
    double max_extent_;
    std::uint64_t content_id_ = newContentId();
    int tx0_ = 0, ty0_ = 0;  ///< tile coordinates of tiles_[0]
    int ntx_ = 0, nty_ = 0;
    std::vector<std::shared_ptr<const Tile>> tiles_;  ///< row-major, nullptr = unknown
};

}  // namespace rbpf::map
