#include <rbpf/map/TiledGrid.h>

#include <rbpf/core/Errors.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <unordered_set>

namespace rbpf::map {

namespace {

std::int16_t toRaw(double log_odds) {
    const double v = std::round(log_odds * TiledGrid::kScale);
    return static_cast<std::int16_t>(std::clamp(v, -32767.0, 32767.0));
}

// Our int16 log-odds of "occupied" -> MRPT's cell value, built once for every value. MRPT cells
// hold the probability of being free (getCell() is 1 for free space, as in its images).
const std::vector<GridCells::Cell>& rawToCellLut() {
    static const auto lut = [] {
        std::vector<GridCells::Cell> t(65536);
        for (int r = -32768; r <= 32767; ++r) {
            const double l = r / TiledGrid::kScale;
            const float p_free = static_cast<float>(1.0 / (1.0 + std::exp(l)));
            t[static_cast<std::size_t>(r + 32768)] = freeProbabilityCell(p_free);
        }
        return t;
    }();
    return lut;
}

/// The writable object behind a copy-on-write slot: allocates an empty one or clones a shared
/// one.
template <class T>
T& writableSlot(std::shared_ptr<const T>& slot) {
    if (!slot) {
        auto t = std::make_shared<T>();
        T& ref = *t;
        slot = std::move(t);
        return ref;
    }
    if (slot.use_count() > 1) {
        auto t = std::make_shared<T>(*slot);
        T& ref = *t;
        slot = std::move(t);
        return ref;
    }
    // Sole owner: another grid that shared this tile released it, possibly from another thread
    // after reading it. Pair with that release before writing.
    std::atomic_thread_fence(std::memory_order_acquire);
    // The tile was created non-const by make_shared<T> and nobody else holds it.
    return const_cast<T&>(*slot);
}

/// Moves the row-major `tiles` of an (ntx x nty) index at tile (tx0, ty0) into one of
/// (nw x nh) at (nx0, ny0), which contains it.
template <class T>
void regrid(std::vector<std::shared_ptr<const T>>& tiles, int tx0, int ty0, int ntx, int nty,
            int nx0, int ny0, int nw, int nh) {
    std::vector<std::shared_ptr<const T>> grown(static_cast<std::size_t>(nw) * nh);
    if (!tiles.empty())
        for (int ty = 0; ty < nty; ++ty)
            for (int tx = 0; tx < ntx; ++tx)
                grown[static_cast<std::size_t>(ty + ty0 - ny0) * nw + (tx + tx0 - nx0)] =
                    std::move(tiles[static_cast<std::size_t>(ty) * ntx + tx]);
    tiles = std::move(grown);
}

}  // namespace

void TiledGrid::Tile::rebuildOccupied() {
    for (int y = 0; y < kTileSize; ++y) {
        std::uint32_t row = 0;
        for (int x = 0; x < kTileSize; ++x)
            if (cells[static_cast<std::size_t>((y << kTileBits) | x)] > 0) row |= 1u << x;
        occupied[static_cast<std::size_t>(y)] = row;
    }
}

std::uint64_t TiledGrid::newContentId() {
    static std::atomic<std::uint64_t> next{1};
    return next.fetch_add(1, std::memory_order_relaxed);
}

TiledGrid::TiledGrid(double resolution, double max_extent)
    : resolution_(resolution), inv_resolution_(1.0 / resolution), max_extent_(max_extent) {}

TiledGrid::TiledGrid(TiledGrid&& other) noexcept : TiledGrid(other.resolution_, other.max_extent_) {
    *this = std::move(other);
}

TiledGrid& TiledGrid::operator=(TiledGrid&& other) noexcept {
    if (this == &other) return *this;
    resolution_ = other.resolution_;
    inv_resolution_ = other.inv_resolution_;
    max_extent_ = other.max_extent_;
    content_id_ = other.content_id_;
    tx0_ = other.tx0_;
    ty0_ = other.ty0_;
    ntx_ = other.ntx_;
    nty_ = other.nty_;
    tiles_ = std::move(other.tiles_);
    other.tiles_.clear();
    other.tx0_ = other.ty0_ = other.ntx_ = other.nty_ = 0;
    other.content_id_ = newContentId();
    return *this;
}

TiledGrid TiledGrid::fromTiles(double resolution, double max_extent, const Layout& layout,
                               std::vector<std::shared_ptr<const Tile>> tiles) {
    if (layout.ntx < 0 || layout.nty < 0 ||
        tiles.size() != static_cast<std::size_t>(layout.ntx) * static_cast<std::size_t>(layout.nty))
        throw RuntimeError("TiledGrid::fromTiles: " + std::to_string(tiles.size()) +
                           " tiles for an index of " + std::to_string(layout.ntx) + " x " +
                           std::to_string(layout.nty));
    TiledGrid g(resolution, max_extent);
    g.tx0_ = layout.tx0;
    g.ty0_ = layout.ty0;
    g.ntx_ = layout.ntx;
    g.nty_ = layout.nty;
    g.tiles_ = std::move(tiles);
    return g;
}

void TiledGrid::checkExtent(double x0, double y0, double x1, double y1) const {
    const double w = (x1 - x0 + 1.0) * resolution_, h = (y1 - y0 + 1.0) * resolution_;
    if (max_extent_ > 0.0 && !(w <= max_extent_ && h <= max_extent_)) {
        char buf[200];
        std::snprintf(buf, sizeof buf,
                      "the map would span %.6g m x %.6g m, beyond max_map_extent = %.6g m", w, h,
                      max_extent_);
        throw RuntimeError(buf);
    }
}

void TiledGrid::reserveTiles(int tx_min, int ty_min, int tx_max, int ty_max) {
    if (ntx_ > 0 && tx_min >= tx0_ && ty_min >= ty0_ && tx_max < tx0_ + ntx_ &&
        ty_max < ty0_ + nty_)
        return;
    int nx0 = tx_min, ny0 = ty_min, nx1 = tx_max, ny1 = ty_max;
    if (ntx_ > 0) {
        // Grow with some slack so a robot driving on does not reallocate every scan.
        nx0 = std::min(nx0, tx0_);
        ny0 = std::min(ny0, ty0_);
        nx1 = std::max(nx1, tx0_ + ntx_ - 1);
        ny1 = std::max(ny1, ty0_ + nty_ - 1);
        checkExtent(0.0, 0.0, (nx1 - nx0 + 1.0) * kTileSize - 1.0,
                    (ny1 - ny0 + 1.0) * kTileSize - 1.0);
        if (nx0 < tx0_) nx0 -= 2;
        if (ny0 < ty0_) ny0 -= 2;
        if (nx1 >= tx0_ + ntx_) nx1 += 2;
        if (ny1 >= ty0_ + nty_) ny1 += 2;
    }
    const int nw = nx1 - nx0 + 1, nh = ny1 - ny0 + 1;
    regrid(tiles_, tx0_, ty0_, ntx_, nty_, nx0, ny0, nw, nh);
    tx0_ = nx0;
    ty0_ = ny0;
    ntx_ = nw;
    nty_ = nh;
}

TiledGrid::Tile& TiledGrid::writableTile(int cx, int cy) {
    return writableSlot(tiles_[static_cast<std::size_t>(slotOf(cx, cy))]);
}

void TiledGrid::addLogOdds(int cx, int cy, double delta, double clamp) {
    content_id_ = newContentId();
    reserveTiles(cx >> kTileBits, cy >> kTileBits, cx >> kTileBits, cy >> kTileBits);
    Tile& tile = writableTile(cx, cy);
    const int i = index(cx, cy);
    const int lim = toRaw(clamp);
    tile.set(i, static_cast<std::int16_t>(std::clamp(
                    tile.cells[static_cast<std::size_t>(i)] + static_cast<int>(toRaw(delta)), -lim,
                    lim)));
}

namespace {

/// Adds `delta` to cell i of `tile`, clamped to +-clamp. The occupied bit (Tile::set's) changes
/// only when the cell crosses 0, which few updates do: most rays' cells stay on one side. A
/// value v is above 0 when v - 1 is not negative, so the bit changes when before - 1 and
/// after - 1 differ in sign (int16 values: no overflow).
inline void addClamped(TiledGrid::Tile& tile, int i, int delta, int clamp) {
    std::int16_t& cell = tile.cells[static_cast<std::size_t>(i)];
    const int before = cell;
    const int after = std::clamp(before + delta, -clamp, clamp);
    cell = static_cast<std::int16_t>(after);
    if (((before - 1) ^ (after - 1)) < 0)
        tile.occupied[static_cast<std::size_t>(i >> TiledGrid::kTileBits)] ^=
            1u << (i & (TiledGrid::kTileSize - 1));
}

}  // namespace

template <bool XMajor>
void TiledGrid::walkRay(int x0, int y0, int x1, int y1, bool mark_end, std::int16_t miss,
                        std::int16_t hit, std::int16_t clamp) {
    // Bresenham's line from the sensor cell to the end cell (the all-octant form: e2 = 2 err
    // decides a step in x when e2 >= dy and in y when e2 <= dx). Along the major axis, the one of
    // max(|dx|, |dy|), every one of its steps moves a cell; the minor axis moves when the error
    // says so: along x when e2 <= dx, along y when e2 >= dy. The walk keeps that test's margin,
    // d = dx - e2 along x and e2 - dy along y, and takes the minor step under the mask of d's
    // sign instead of a branch: the steps' pattern follows the line's slope, which a branch
    // predictor mispredicts about once a cell in ten (docs/PERFORMANCE.md, "Branches").
    // Inside a tile the walk moves the cell's index (x: +-1, y: +-kTileSize). Each axis counts
    // the cells left before it leaves the tile; the tile is looked up again when one runs out.
    constexpr int kMask = kTileSize - 1;
    constexpr bool kX = XMajor;
    const int dx = std::abs(x1 - x0), dy = -std::abs(y1 - y0);
    const int sx = x0 < x1 ? 1 : -1, sy = y0 < y1 ? 1 : -1;
    const int row = sy * kTileSize;
    // What d and the index take on every step and, under the mask, on a minor step: err moves
    // by dy (along x) or dx (along y) on every step and by the other on a minor one, and d by
    // twice that, with the sign turned along x.
    const int d_major = kX ? -2 * dy : 2 * dx, d_minor = kX ? -2 * dx : 2 * dy;
    const int i_major = kX ? sx : row, i_minor = kX ? row : sx;
    const int major_step = kX ? sx : sy, minor_step = kX ? sy : sx;
    const int major_end = kX ? x1 : y1;
    const auto cellsLeft = [](int v, int s) { return s > 0 ? kMask - (v & kMask) : (v & kMask); };
    int d = kX ? -dx - 2 * dy : 2 * dx + dy;  // err = dx + dy
    Tile* tile = &writableTile(x0, y0);
    int i = index(x0, y0);
    int major_left = cellsLeft(kX ? x0 : y0, major_step);
    int minor_left = cellsLeft(kX ? y0 : x0, minor_step);
    // The minor axis's tile; where the walk is in it follows from minor_left, and the major
    // axis's cell from the steps left.
    int minor_tile = (kX ? y0 : x0) >> kTileBits;
    for (int steps = kX ? dx : -dy; steps > 0; --steps) {
        addClamped(*tile, i, miss, clamp);
        const int stays = d >> 31;  // all ones: the minor axis stays
        d += d_major + d_minor - (d_minor & stays);
        i += i_major + i_minor - (i_minor & stays);
        --major_left;
        minor_left += -1 - stays;
        if ((major_left | minor_left) < 0) {
            if (minor_left < 0) {
                minor_tile += minor_step;
                minor_left = kMask;
            }
            const int minor =
                minor_tile * kTileSize + (minor_step > 0 ? kMask - minor_left : minor_left);
            const int major = major_end - major_step * (steps - 1);
            const int x = kX ? major : minor, y = kX ? minor : major;
            tile = &writableTile(x, y);
            i = index(x, y);
            major_left = cellsLeft(major, major_step);
        }
    }
    addClamped(*tile, i, mark_end ? hit : miss, clamp);
}

void TiledGrid::castRay(int x0, int y0, int x1, int y1, bool mark_end, std::int16_t miss,
                        std::int16_t hit, std::int16_t clamp) {
    if (std::abs(x1 - x0) >= std::abs(y1 - y0))
        walkRay<true>(x0, y0, x1, y1, mark_end, miss, hit, clamp);
    else
        walkRay<false>(x0, y0, x1, y1, mark_end, miss, hit, clamp);
}

void TiledGrid::insertScan(const Pose2& robot, const Pose2& sensor_on_robot,
                           const std::vector<float>& ranges,
                           const std::vector<unsigned char>& valid, double angle_min,
                           double angle_increment, double max_usable_range, double sensor_max_range,
                           const OccupancyUpdate& update) {
    const Pose2 sensor = robot.oplus(sensor_on_robot);
    const double usable = max_usable_range > 0.0 ? max_usable_range : sensor_max_range;

    struct Ray {
        int x, y;
        bool hit;
        double wx, wy;  ///< the endpoint (cells)
    };
    std::vector<Ray> rays;
    rays.reserve(ranges.size());
    // Bounds in cells, as doubles: checked against the extent before any becomes an int.
    double lo_x = std::floor(sensor.x * inv_resolution_),
           lo_y = std::floor(sensor.y * inv_resolution_);
    double hi_x = lo_x, hi_y = lo_y;
    for (std::size_t k = 0; k < ranges.size(); ++k) {
        const double r = ranges[k];
        if (!std::isfinite(r) || r <= 0.0) continue;
        const bool is_valid = k < valid.size() && valid[k];
        // A beam without a return carries free space only when it reached the sensor's range
        // (a "max-range" reading); other invalid beams (too close, errors) carry nothing.
        if (!is_valid && !(sensor_max_range > 0.0 && r >= sensor_max_range - 1e-3) && r < usable)
            continue;
        const bool hit = is_valid && r <= usable;
        const double len = std::min(r, usable);
        const double a = sensor.theta + angle_min + static_cast<double>(k) * angle_increment;
        const double wx = (sensor.x + len * std::cos(a)) * inv_resolution_;
        const double wy = (sensor.y + len * std::sin(a)) * inv_resolution_;
        rays.push_back({0, 0, hit, wx, wy});
        lo_x = std::min(lo_x, std::floor(wx));
        hi_x = std::max(hi_x, std::floor(wx));
        lo_y = std::min(lo_y, std::floor(wy));
        hi_y = std::max(hi_y, std::floor(wy));
    }
    if (rays.empty()) return;
    content_id_ = newContentId();
    if (ntx_ > 0)
        checkExtent(std::min(lo_x, static_cast<double>(tx0_) * kTileSize),
                    std::min(lo_y, static_cast<double>(ty0_) * kTileSize),
                    std::max(hi_x, (static_cast<double>(tx0_) + ntx_) * kTileSize - 1.0),
                    std::max(hi_y, (static_cast<double>(ty0_) + nty_) * kTileSize - 1.0));
    else
        checkExtent(lo_x, lo_y, hi_x, hi_y);
    const int sx = cellX(sensor.x), sy = cellY(sensor.y);
    int min_x = sx, max_x = sx, min_y = sy, max_y = sy;
    for (Ray& ray : rays) {
        ray.x = static_cast<int>(std::floor(ray.wx));
        ray.y = static_cast<int>(std::floor(ray.wy));
        min_x = std::min(min_x, ray.x);
        max_x = std::max(max_x, ray.x);
        min_y = std::min(min_y, ray.y);
        max_y = std::max(max_y, ray.y);
    }
    reserveTiles(min_x >> kTileBits, min_y >> kTileBits, max_x >> kTileBits, max_y >> kTileBits);
    const std::int16_t miss = toRaw(update.miss), hit = toRaw(update.hit),
                       clamp = toRaw(update.clamp);
    for (const Ray& ray : rays) castRay(sx, sy, ray.x, ray.y, ray.hit, miss, hit, clamp);
}

bool TiledGrid::bounds(int& cx_min, int& cy_min, int& cx_max, int& cy_max) const {
    int tx_min = std::numeric_limits<int>::max(), ty_min = tx_min;
    int tx_max = std::numeric_limits<int>::min(), ty_max = tx_max;
    for (int ty = 0; ty < nty_; ++ty)
        for (int tx = 0; tx < ntx_; ++tx)
            if (tiles_[static_cast<std::size_t>(ty) * ntx_ + tx]) {
                tx_min = std::min(tx_min, tx);
                tx_max = std::max(tx_max, tx);
                ty_min = std::min(ty_min, ty);
                ty_max = std::max(ty_max, ty);
            }
    if (tx_min > tx_max) return false;
    cx_min = (tx_min + tx0_) * kTileSize;
    cy_min = (ty_min + ty0_) * kTileSize;
    cx_max = (tx_max + tx0_ + 1) * kTileSize;
    cy_max = (ty_max + ty0_ + 1) * kTileSize;
    return true;
}

std::size_t TiledGrid::tileCount() const {
    return static_cast<std::size_t>(
        std::count_if(tiles_.begin(), tiles_.end(), [](const auto& t) { return t != nullptr; }));
}

std::size_t TiledGrid::bytes() const {
    return tileCount() * sizeof(Tile) + tiles_.size() * sizeof(tiles_[0]) + sizeof(*this);
}

std::size_t TiledGrid::sharedBytes(const std::vector<const TiledGrid*>& grids) {
    std::unordered_set<const Tile*> unique;
    std::size_t index_bytes = 0;
    for (const TiledGrid* g : grids) {
        index_bytes += g->tiles_.size() * sizeof(g->tiles_[0]) + sizeof(*g);
        for (const auto& t : g->tiles_)
            if (t) unique.insert(t.get());
    }
    return unique.size() * sizeof(Tile) + index_bytes;
}

bool TiledGrid::sharesTileWith(const TiledGrid& other, int cx, int cy) const {
    const Tile* a = tileOf(cx, cy);
    return a != nullptr && a == other.tileOf(cx, cy);
}

GridCells::Cell TiledGrid::cellValue(std::int16_t raw) {
    return rawToCellLut()[static_cast<std::size_t>(raw + 32768)];
}

GridCells TiledGrid::toCells() const {
    int cx0 = 0, cy0 = 0, cx1 = kTileSize, cy1 = kTileSize;
    bounds(cx0, cy0, cx1, cy1);
    const auto res = static_cast<float>(resolution_);
    GridCells out = unknownGrid(
        static_cast<float>(cx0 * resolution_), static_cast<float>(cx1 * resolution_),
        static_cast<float>(cy0 * resolution_), static_cast<float>(cy1 * resolution_), res);
    // The bounds are rounded to the resolution as MRPT rounds them; map the cells back to ours
    // by their centres.
    const auto& lut = rawToCellLut();
    const int w = static_cast<int>(out.size_x), h = static_cast<int>(out.size_y);
    const int off_x = cellX(out.x_min + 0.5 * resolution_);
    const int off_y = cellY(out.y_min + 0.5 * resolution_);
    // Every cell starts at p = 0.5, which is what unallocated tiles hold; only the allocated
    // tiles are converted, a row of a tile at a time (most of an outdoor map's box is
    // unexplored).
    for (int ty = 0; ty < nty_; ++ty)
        for (int tx = 0; tx < ntx_; ++tx) {
            const Tile* t = tiles_[static_cast<std::size_t>(ty) * ntx_ + tx].get();
            if (!t) continue;
            const int tile_cx = (tx0_ + tx) * kTileSize, tile_cy = (ty0_ + ty) * kTileSize;
            const int i0 = std::max(0, tile_cx - off_x),
                      i1 = std::min(w, tile_cx + kTileSize - off_x);
            const int j0 = std::max(0, tile_cy - off_y),
                      j1 = std::min(h, tile_cy + kTileSize - off_y);
            for (int j = j0; j < j1; ++j) {
                GridCells::Cell* row = out.row(static_cast<std::uint32_t>(j));
                const std::int16_t* src =
                    &t->cells[static_cast<std::size_t>(index(off_x + i0, off_y + j))];
                for (int i = i0; i < i1; ++i)
                    row[i] = lut[static_cast<std::size_t>(src[i - i0] + 32768)];
            }
        }
    return out;
}

}  // namespace rbpf::map
