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
    using Tile = map::TiledGrid::Tile;
    constexpr int kBits = map::TiledGrid::kTileBits, kMask = map::TiledGrid::kTileSize - 1;
    const int r = radius_;
    if (r > kMaxWindowRadius) return nearestD2CellByCell(grid, cx, cy);
    // The nearest occupied cell by rows of occupied bits (Tile::occupied), the rows taken
    // outwards from the point's (|dy| = 0, 1, ...) until no nearer cell can follow. The window
    // (2r+1 cells) is narrower than a tile: each row lies in at most two tiles side by side, and
    // the rows in the point's tile row and at most one other; tiles are looked up as rows need
    // them. Most points of a pose near the truth fall on a wall: their own cell is tested first.
    const Tile* own = grid.tileOf(cx, cy);
    if (own && ((own->occupied[static_cast<std::size_t>(cy & kMask)] >> (cx & kMask)) & 1u))
        return 0;
    const int x0 = cx - r, x1 = cx + r;
    const int shift = x0 & kMask;
    const std::uint32_t width_mask =
        2 * r + 1 >= 32 ? ~std::uint32_t{0} : (std::uint32_t{1} << (2 * r + 1)) - 1;
    const bool two = (x0 >> kBits) != (x1 >> kBits);
    const int own_row = cy >> kBits;
    // [0]: the point's tile row, [1]: the other one; each its left and right tile.
    const Tile* tiles[2][2] = {{nullptr, nullptr}, {nullptr, nullptr}};
    bool fetched[2] = {false, false};
    const auto rowBits = [&](int y) {
        const int slot = (y >> kBits) == own_row ? 0 : 1;
        if (!fetched[slot]) {
            fetched[slot] = true;
            tiles[slot][0] = grid.tileOf(x0, y);
            tiles[slot][1] = two ? grid.tileOf(x1, y) : nullptr;
        }
        const Tile* const* t = tiles[slot];
        const auto ry = static_cast<std::size_t>(y & kMask);
        std::uint64_t bits = t[0] ? t[0]->occupied[ry] : 0u;
        if (t[1]) bits |= static_cast<std::uint64_t>(t[1]->occupied[ry]) << 32;
        return static_cast<std::uint32_t>(bits >> shift) & width_mask;
    };
    // Bit i of a row is the cell at dx = i - r.
    const std::uint32_t left_mask = (std::uint32_t{2} << r) - 1;  // dx <= 0
    int best = kNone;                                             // dx^2 + dy^2
    for (int k = 0; k <= r && k * k < best; ++k)
        for (int side = 0; side < (k == 0 ? 1 : 2); ++side) {
            const std::uint32_t bits = rowBits(side == 0 ? cy + k : cy - k);
            if (const std::uint32_t left = bits & left_mask) {
                const int dx = r - (31 - __builtin_clz(left));
                best = std::min(best, dx * dx + k * k);
            }
            if (const std::uint32_t right = bits >> r) {
                const int dx = __builtin_ctz(right);
                best = std::min(best, dx * dx + k * k);
            }
        }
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
        if (s.generation == generation_ && s.cx == cx && s.cy == cy) return s.d2;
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

double LikelihoodField::pointTerm(const map::TiledGrid& grid, const ScanPoints& points,
                                  std::size_t k, const Pose2& pose, double c, double s) const {
    return pointTerm(grid, placedX(pose.x, points.x[k], points.y[k], c, s),
                     placedY(pose.y, points.x[k], points.y[k], c, s));
}

LikelihoodField::CellMemo& LikelihoodField::threadMemo() {
    thread_local std::unique_ptr<CellMemo> memo;
    if (!memo) memo = std::make_unique<CellMemo>();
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

double LikelihoodField::logLikelihood(const map::TiledGrid& grid, const ScanPoints& points,
                                      const Pose2& pose) const {
    // The hottest loop of every filter.
    CellMemo& memo = threadMemo();
    memo.bind(grid.contentId(), id_);
    const double c = std::cos(pose.theta), s = std::sin(pose.theta);
    double sum = 0.0;
    for (std::size_t k = 0; k < points.size(); ++k) {
        const int cx = grid.cellX(placedX(pose.x, points.x[k], points.y[k], c, s));
        const int cy = grid.cellY(placedY(pose.y, points.x[k], points.y[k], c, s));
        sum += termOfD2(memo.d2(cx, cy, [&] { return nearestD2(grid, cx, cy); }));
    }
    return p_.lambda * sum;
}

void LikelihoodField::logLikelihood(const map::TiledGrid& grid, const ScanPoints& points,
                                    const PoseLattice& lattice, std::vector<double>& out) const {
    // The proposal's grid: most of the likelihood's evaluations. At one heading a point's world
    // x depends on the pose's x alone and its y on the pose's y alone (placedX, placedY); poses
    // a fraction of a cell apart put it in the same cell, whose term is then taken once. Each
    // pose's sum adds the same terms in the same order as the single-pose loop.
    CellMemo& memo = threadMemo();
    memo.bind(grid.contentId(), id_);
    const std::size_t nx = lattice.x.size(), ny = lattice.y.size(), nt = lattice.theta.size();
    out.assign(lattice.size(), 0.0);
    thread_local std::vector<int> cxs, cys;
    thread_local std::vector<double> column;  // the terms of one cell column, by y
    cxs.resize(nx);
    cys.resize(ny);
    column.resize(ny);
    for (std::size_t k = 0; k < nt; ++k) {
        const double c = std::cos(lattice.theta[k]), s = std::sin(lattice.theta[k]);
        for (std::size_t q = 0; q < points.size(); ++q) {
            for (std::size_t i = 0; i < nx; ++i)
                cxs[i] = grid.cellX(placedX(lattice.x[i], points.x[q], points.y[q], c, s));
            for (std::size_t j = 0; j < ny; ++j)
                cys[j] = grid.cellY(placedY(lattice.y[j], points.x[q], points.y[q], c, s));
            for (std::size_t i = 0; i < nx; ++i) {
                const int cx = cxs[i];
                if (i == 0 || cx != cxs[i - 1])  // a new column: its terms, by y
                    for (std::size_t j = 0; j < ny; ++j) {
                        const int cy = cys[j];
                        const auto compute = [&] { return nearestD2(grid, cx, cy); };
                        column[j] = j > 0 && cy == cys[j - 1] ? column[j - 1]
                                                              : termOfD2(memo.d2(cx, cy, compute));
                    }
                double* sums = &out[i * ny * nt + k];
                for (std::size_t j = 0; j < ny; ++j) sums[j * nt] += column[j];
            }
        }
    }
    for (double& v : out) v = p_.lambda * v;
}

}  // namespace rbpf::filter
