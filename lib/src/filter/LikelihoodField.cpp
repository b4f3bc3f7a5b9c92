#include <rbpf/core/Errors.h>
#include <rbpf/filter/LikelihoodField.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <memory>
#include <tuple>

namespace rbpf::filter {

namespace {

bool isOccupied(const map::TiledGrid& grid, int x, int y) {
    const map::TiledGrid::Tile* t = grid.tileOf(x, y);
    return t && t->cells[map::TiledGrid::index(x, y)] > 0;
}

// Where point (px, py) of a scan lands with a pose at (x, y) whose heading has cosine c and sine
// s. Every form of the likelihood places its points with these two expressions, so a point falls
// in the same cell, to the bit, whichever form evaluates the pose.
double placedX(double x, double px, double py, double c, double s) { return x + c * px - s * py; }
double placedY(double y, double px, double py, double c, double s) { return y + s * px + c * py; }

std::uint64_t newFieldId() {
    static std::atomic<std::uint64_t> next{1};
    return next.fetch_add(1, std::memory_order_relaxed);
}

}  // namespace

LikelihoodField::LikelihoodField(const LikelihoodParams& params, double resolution)
    : p_(params), id_(newFieldId()) {
    if (!(resolution > 0.0)) throw ConfigError("resolution must be > 0");
    if (!(p_.std_hit > 0.0)) throw ConfigError("lf_std_hit must be > 0");
    if (p_.decimation < 1) throw ConfigError("lf_decimation must be >= 1");
    miss_term_ = termAtDistance(p_.max_corr_dist);
    // Offsets sorted by distance so the search stops at the first occupied cell.
    const double r_cells = p_.max_corr_dist / resolution;
    const int k = static_cast<int>(std::ceil(r_cells));
    for (int dy = -k; dy <= k; ++dy)
        for (int dx = -k; dx <= k; ++dx) {
            const double d = std::sqrt(static_cast<double>(dx * dx + dy * dy)) * resolution;
            if (d <= p_.max_corr_dist + 1e-9) offsets_.push_back({dx, dy, termAtDistance(d)});
        }
    std::stable_sort(offsets_.begin(), offsets_.end(), [](const Offset& a, const Offset& b) {
        return std::make_tuple(a.dx * a.dx + a.dy * a.dy, a.dy, a.dx) <
               std::make_tuple(b.dx * b.dx + b.dy * b.dy, b.dy, b.dx);
    });
    for (const Offset& o : offsets_) radius_ = std::max({radius_, std::abs(o.dx), std::abs(o.dy)});
    // The term of each squared cell distance within the window, as the offsets have it (the
    // same expression); beyond max_corr_dist the miss value.
    term_by_d2_.assign(static_cast<std::size_t>(2 * radius_ * radius_ + 1), miss_term_);
    for (const Offset& o : offsets_)
        term_by_d2_[static_cast<std::size_t>(o.dx * o.dx + o.dy * o.dy)] = o.term;
}

double LikelihoodField::termAtDistance(double d) const {
    // ALGORITHM.md E2, one beam's term.
    d = std::min(d, p_.max_corr_dist);
    return std::log(p_.z_hit * std::exp(-d * d / (2.0 * p_.std_hit * p_.std_hit)) +
                    p_.z_random / p_.z_max);
}

ScanPoints LikelihoodField::prepare(const io::Scan& scan, double max_range) const {
    ScanPoints pts;
    const std::size_t n = scan.size();
    pts.x.reserve(n / static_cast<std::size_t>(p_.decimation) + 1);
    pts.y.reserve(pts.x.capacity());
    const double cs = std::cos(scan.sensor_pose.theta), ss = std::sin(scan.sensor_pose.theta);
    std::size_t valid_seen = 0;
    for (std::size_t k = 0; k < n; ++k) {
        if (k >= scan.valid.size() || !scan.valid[k]) continue;
        const double r = scan.ranges[k];
        if (!std::isfinite(r) || r <= 0.0 || (max_range > 0.0 && r > max_range)) continue;
        if (valid_seen++ % static_cast<std::size_t>(p_.decimation) != 0) continue;
        const double a = scan.angle(k);
        const double ca = std::cos(a), sa = std::sin(a);
        const double sx = r * ca, sy = r * sa;
        pts.x.push_back(scan.sensor_pose.x + cs * sx - ss * sy);
        pts.y.push_back(scan.sensor_pose.y + ss * sx + cs * sy);
    }
    return pts;
}

int LikelihoodField::nearestD2CellByCell(const map::TiledGrid& grid, int cx, int cy) const {
    for (const Offset& o : offsets_)
        if (isOccupied(grid, cx + o.dx, cy + o.dy)) return o.dx * o.dx + o.dy * o.dy;
    return kNone;
}

int LikelihoodField::nearestD2(const map::TiledGrid& grid, int cx, int cy) const {
    constexpr int kBits = map::TiledGrid::kTileBits, kMask = map::TiledGrid::kTileSize - 1;
    const int r = radius_;
    if (r > kMaxWindowRadius) return nearestD2CellByCell(grid, cx, cy);
    // The nearest occupied cell by rows of occupied bits (Tile::occupied), the rows taken
    // outwards from the point's (|dy| = 0, 1, ...) until no nearer cell can follow. The window
    // (2r+1 cells) is narrower than a tile: each row lies in at most two tiles side by side, and
    // the rows in the point's tile row and at most one other, the one above or below, on the
    // side of the tile the point is nearer. Those up to four tiles are looked up first, whether
    // the window reaches them or not, and a row picks its tile row without a branch
    // (docs/PERFORMANCE.md, "Branches"); bits from a tile the window does not reach lie outside
    // width_mask. An unallocated tile reads as kNoRows.
    static constexpr std::array<std::uint32_t, map::TiledGrid::kTileSize> kNoRows{};
    const int x0 = cx - r, x1 = cx + r;
    const int shift = x0 & kMask;
    const std::uint32_t width_mask =
        2 * r + 1 >= 32 ? ~std::uint32_t{0} : (std::uint32_t{1} << (2 * r + 1)) - 1;
    struct TileRow {
        const std::uint32_t *left, *right;  // the rows of the window's left and right tile
    };
    const auto tileRow = [&](int y) {
        const auto rowsOf = [&](int x) {
            const map::TiledGrid::Tile* t = grid.tileOf(x, y);
            return t ? t->occupied.data() : kNoRows.data();
        };
        return TileRow{rowsOf(x0), rowsOf(x1)};
    };
    const int own_row = cy >> kBits;
    const TileRow own = tileRow(cy);
    const TileRow other = tileRow((cy & kMask) < map::TiledGrid::kTileSize / 2 ? cy - r : cy + r);
    // Bit i of a row is the cell at dx = i - r.
    const auto rowBits = [&](int y) {
        const TileRow& t = (y >> kBits) == own_row ? own : other;
        const auto ry = static_cast<std::size_t>(y & kMask);
        const std::uint64_t bits = t.left[ry] | (static_cast<std::uint64_t>(t.right[ry]) << 32);
        return static_cast<std::uint32_t>(bits >> shift) & width_mask;
    };
    const int to_top = 31 - r;  // moves bit r, dx = 0, to bit 31
    int best = kNone;           // dx^2 + dy^2
    // The nearest cell of `bits` on either side of dx = 0, without a branch on which side holds
    // one: that follows the map, not a pattern a branch predictor learns (docs/PERFORMANCE.md,
    // "Branches"). Shifted so that dx = 0 is bit 31, the left side's nearest cell is the
    // count of leading zeros (the right side's cells shift out); the right side's is the count
    // of trailing zeros from bit r. A side with no cell finds the sentinel bit 31 cells out,
    // farther than any cell of the window (2 r^2 < 31^2 for r <= kMaxWindowRadius): a window
    // with no occupied cell gives a d2 of 31^2 or more, whose term is the miss value.
    const auto take = [&](std::uint32_t bits, int k) {
        const int dx_left = __builtin_clz((bits << to_top) | 1u);
        const int dx_right = __builtin_ctz((bits >> r) | 0x80000000u);
        const int dx = std::min(dx_left, dx_right);
        best = std::min(best, dx * dx + k * k);
    };
    // Most points of a pose near the truth fall on a wall: their own cell makes best 0, which
    // ends the search.
    take(rowBits(cy), 0);
    // The rows at dy = k and -k are as far: the nearer of their cells is the nearer in their
    // union.
    for (int k = 1; k <= r && k * k < best; ++k) take(rowBits(cy + k) | rowBits(cy - k), k);
    return best;
}

double LikelihoodField::pointTerm(const map::TiledGrid& grid, double wx, double wy) const {
    return termOfD2(nearestD2(grid, grid.cellX(wx), grid.cellY(wy)));
}

/// The nearest-obstacle distances found for cells of one grid content, direct-mapped by the
/// cell's position (a 128 x 128 cell window wraps over the plane, so the cells of a scan rarely
/// meet in one slot). Bound to a grid content and a field; binding another empties it.
class LikelihoodField::CellMemo {
   public:
    void bind(std::uint64_t grid, std::uint64_t field) {
        if (grid == grid_ && field == field_) return;
        grid_ = grid;
        field_ = field;
        if (++generation_ == 0) {  // wrapped: entries of an old generation could match again
            slots_.fill(Slot{});
            generation_ = 1;
        }
    }
    /// The memoised d2 of (cx, cy), or computes and keeps it.
    template <class Compute>
    int d2(int cx, int cy, const Compute& compute) {
        Slot& s = slots_[static_cast<std::size_t>(((cy & kMask) << kBits) | (cx & kMask))];
        // One test for the three fields: which lookups hit follows the map.
        if (((s.generation ^ generation_) | static_cast<std::uint32_t>(s.cx ^ cx) |
             static_cast<std::uint32_t>(s.cy ^ cy)) == 0)
            return s.d2;
        s = {cx, cy, generation_, compute()};
        return s.d2;
    }

   private:
    static constexpr int kBits = 7, kMask = (1 << kBits) - 1;
    struct Slot {
        int cx = 0, cy = 0;
        std::uint32_t generation = 0;
        int d2 = 0;
    };
    std::array<Slot, std::size_t{1} << (2 * kBits)> slots_{};
    std::uint64_t grid_ = 0, field_ = 0;  ///< ids are never 0
    std::uint32_t generation_ = 0;
};

inline double LikelihoodField::memoTerm(CellMemo& memo, const map::TiledGrid& grid, int cx,
                                        int cy) const {
    return termOfD2(memo.d2(cx, cy, [&] { return nearestD2(grid, cx, cy); }));
}

LikelihoodField::CellMemo& LikelihoodField::memoFor(const map::TiledGrid& grid) const {
    thread_local std::unique_ptr<CellMemo> memo;
    if (!memo) memo = std::make_unique<CellMemo>();
    memo->bind(grid.contentId(), id_);
    return *memo;
}

std::vector<Pose2> PoseLattice::poses() const {
    std::vector<Pose2> out;
    out.reserve(size());
    for (const double px : x)
        for (const double py : y)
            for (const double pt : theta) out.push_back({px, py, pt});
    return out;
}

template <class Sink>
void LikelihoodField::eachTerm(const map::TiledGrid& grid, const ScanPoints& points,
                               const Pose2& pose, const Sink& sink) const {
    // The hottest loop of every filter.
    CellMemo& memo = memoFor(grid);
    const double c = std::cos(pose.theta), s = std::sin(pose.theta);
    for (std::size_t k = 0; k < points.size(); ++k) {
        const int cx = grid.cellX(placedX(pose.x, points.x[k], points.y[k], c, s));
        const int cy = grid.cellY(placedY(pose.y, points.x[k], points.y[k], c, s));
        sink(k, memoTerm(memo, grid, cx, cy));
    }
}

double LikelihoodField::logLikelihood(const map::TiledGrid& grid, const ScanPoints& points,
                                      const Pose2& pose) const {
    double sum = 0.0;
    eachTerm(grid, points, pose, [&](std::size_t, double term) { sum += term; });
    return p_.lambda * sum;
}

void LikelihoodField::pointTerms(const map::TiledGrid& grid, const ScanPoints& points,
                                 const Pose2& pose, std::vector<double>& out) const {
    out.resize(points.size());
    eachTerm(grid, points, pose, [&](std::size_t k, double term) { out[k] = term; });
}

void LikelihoodField::logLikelihoodOfSteps(const map::TiledGrid& grid, const ScanPoints& points,
                                           const Pose2& pose, double step,
                                           std::array<double, 4>& out) const {
    // A move along x keeps every point's y, and so its cell row; a move along y keeps its cell
    // column. A point whose cell a move leaves unchanged adds the term of its cell at `pose`,
    // taken once. Each move's sum adds the same terms in the same order as the single-pose
    // loop at that move's pose (x + (-step) is x - step to the bit).
    CellMemo& memo = memoFor(grid);
    const double c = std::cos(pose.theta), s = std::sin(pose.theta);
    const double xs[2] = {pose.x + step, pose.x - step}, ys[2] = {pose.y + step, pose.y - step};
    double sums[4] = {0.0, 0.0, 0.0, 0.0};
    const auto term = [&](int x, int y) { return memoTerm(memo, grid, x, y); };
    for (std::size_t k = 0; k < points.size(); ++k) {
        const double px = points.x[k], py = points.y[k];
        const int cx = grid.cellX(placedX(pose.x, px, py, c, s));
        const int cy = grid.cellY(placedY(pose.y, px, py, c, s));
        const double own = term(cx, cy);
        for (int i = 0; i < 2; ++i) {
            const int mx = grid.cellX(placedX(xs[i], px, py, c, s));
            const int my = grid.cellY(placedY(ys[i], px, py, c, s));
            sums[i] += mx == cx ? own : term(mx, cy);
            sums[2 + i] += my == cy ? own : term(cx, my);
        }
    }
    for (int i = 0; i < 4; ++i) out[static_cast<std::size_t>(i)] = p_.lambda * sums[i];
}

void LikelihoodField::logLikelihood(const map::TiledGrid& grid, const ScanPoints& points,
                                    const PoseLattice& lattice, std::vector<double>& out) const {
    // The proposal's grid: most of the likelihood's evaluations. At one heading a point's world
    // x depends on the pose's x alone and its y on the pose's y alone (placedX, placedY); poses
    // a fraction of a cell apart put it in the same cell, whose term is then taken once. Each
    // pose's sum adds the same terms in the same order as the single-pose loop.
    out.assign(lattice.size(), 0.0);
    if (lattice.size() == 0) return;
    CellMemo& memo = memoFor(grid);
    const std::size_t nx = lattice.x.size(), ny = lattice.y.size(), nt = lattice.theta.size();
    // For one point at one heading: the cell columns its x's fall in, each once in the order
    // met, and which of them each x falls in (rank_x); the same for the rows and y's; the term
    // of every (column, row). Counting instead of branching on "the same cell as the last x":
    // which x's share a cell follows the point's place, which a branch predictor cannot learn
    // (docs/PERFORMANCE.md, "Branches").
    thread_local std::vector<int> cols, rows, rank_x, rank_y;
    thread_local std::vector<double> terms;  // by column, then row
    // The sums by heading, then x, then y.
    thread_local std::vector<double> sums;
    cols.resize(nx);
    rows.resize(ny);
    rank_x.resize(nx);
    rank_y.resize(ny);
    terms.resize(nx * ny);
    sums.assign(lattice.size(), 0.0);
    // The distinct cells of cells(0), ..., cells(n - 1) as they come (a cell equal to the last
    // one found adds none) into `distinct`, and each one's index there into `rank`; returns
    // their count.
    const auto distinctCells = [](std::size_t n, const auto& cells, std::vector<int>& distinct,
                                  std::vector<int>& rank) {
        distinct[0] = cells(0);
        rank[0] = 0;
        std::size_t count = 1;
        for (std::size_t i = 1; i < n; ++i) {
            const int cell = cells(i);
            count += cell != distinct[count - 1] ? 1 : 0;
            distinct[count - 1] = cell;  // rewrites the last one when it is the same
            rank[i] = static_cast<int>(count - 1);
        }
        return count;
    };
    for (std::size_t k = 0; k < nt; ++k) {
        const double c = std::cos(lattice.theta[k]), s = std::sin(lattice.theta[k]);
        for (std::size_t q = 0; q < points.size(); ++q) {
            const double px = points.x[q], py = points.y[q];
            const std::size_t ncols = distinctCells(
                nx, [&](std::size_t i) { return grid.cellX(placedX(lattice.x[i], px, py, c, s)); },
                cols, rank_x);
            const std::size_t nrows = distinctCells(
                ny, [&](std::size_t j) { return grid.cellY(placedY(lattice.y[j], px, py, c, s)); },
                rows, rank_y);
            for (std::size_t a = 0; a < ncols; ++a)
                for (std::size_t b = 0; b < nrows; ++b)
                    terms[a * nrows + b] = memoTerm(memo, grid, cols[a], rows[b]);
            for (std::size_t i = 0; i < nx; ++i) {
                const double* column = &terms[static_cast<std::size_t>(rank_x[i]) * nrows];
                double* row = &sums[(k * nx + i) * ny];
                for (std::size_t j = 0; j < ny; ++j)
                    row[j] += column[static_cast<std::size_t>(rank_y[j])];
            }
        }
    }
    for (std::size_t k = 0; k < nt; ++k)
        for (std::size_t i = 0; i < nx; ++i)
            for (std::size_t j = 0; j < ny; ++j)
                out[(i * ny + j) * nt + k] = p_.lambda * sums[(k * nx + i) * ny + j];
}

}  // namespace rbpf::filter
