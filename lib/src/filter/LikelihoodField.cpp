#include <rbpf/core/Errors.h>
#include <rbpf/filter/LikelihoodField.h>

#include <algorithm>
#include <cmath>
#include <tuple>

namespace rbpf::filter {

namespace {

/// Largest sub-cell term table (doubles); beyond it the term is computed exactly.
constexpr std::size_t kMaxTableSize = std::size_t{1} << 16;
/// Target interpolation error of the table, log units.
constexpr double kTableError = 5e-7;

}  // namespace

LikelihoodField::LikelihoodField(const LikelihoodParams& params, double resolution)
    : p_(params), resolution_(resolution) {
    if (!(resolution > 0.0)) throw ConfigError("resolution must be > 0");
    inv_resolution_ = 1.0 / resolution_;
    if (!(p_.std_hit > 0.0)) throw ConfigError("lf_std_hit must be > 0");
    if (p_.decimation < 1) throw ConfigError("lf_decimation must be >= 1");
    miss_term_ = termAtDistance(p_.max_corr_dist);
    // Offsets sorted by distance so the search stops at the first occupied cell.
    const double r_cells = p_.max_corr_dist / resolution_;
    const int k = static_cast<int>(std::ceil(r_cells));
    for (int dy = -k; dy <= k; ++dy)
        for (int dx = -k; dx <= k; ++dx) {
            const double d = std::sqrt(static_cast<double>(dx * dx + dy * dy)) * resolution_;
            if (d <= p_.max_corr_dist + 1e-9) offsets_.push_back({dx, dy, termAtDistance(d)});
        }
    std::stable_sort(offsets_.begin(), offsets_.end(), [](const Offset& a, const Offset& b) {
        return std::make_tuple(a.dx * a.dx + a.dy * a.dy, a.dy, a.dx) <
               std::make_tuple(b.dx * b.dx + b.dy * b.dy, b.dy, b.dx);
    });
    if (p_.subcell) buildSubcell();
}

void LikelihoodField::buildSubcell() {
    // Each cell is split into sub_bins_ x sub_bins_ bins, each with its own offset list sorted
    // by a lower bound: a point lies within rb = sqrt(2) / (2 sub_bins_) cells of its bin's
    // centre, so its distance to the centre of the cell at offset (dx, dy) is at least that
    // of the bin centre minus rb (triangle inequality). Finer bins stop the search sooner;
    // huge radii (over 64 cells) get one bin so the lists stay small.
    const double r_cells = p_.max_corr_dist / resolution_;
    limit2_cells_ = r_cells * r_cells;
    sub_bins_ = r_cells <= 64.0 ? kMaxSubBins : 1;
    const int nb = sub_bins_;
    const double rb = std::sqrt(0.5) / nb;
    const int k = static_cast<int>(std::ceil(r_cells + 1.0));
    for (int by = 0; by < nb; ++by)
        for (int bx = 0; bx < nb; ++bx) {
            const double bcx = (bx + 0.5) / nb - 0.5, bcy = (by + 0.5) / nb - 0.5;
            const std::size_t first = sub_offsets_.size();
            for (int dy = -k; dy <= k; ++dy)
                for (int dx = -k; dx <= k; ++dx) {
                    const double lower = std::max(0.0, std::hypot(dx - bcx, dy - bcy) - rb - 1e-9);
                    // Rounded down to float so that it stays a lower bound.
                    const float lower2 = std::nextafter(static_cast<float>(lower * lower), 0.0f);
                    if (lower * lower < limit2_cells_)
                        sub_offsets_.push_back({std::max(lower2, 0.0f),
                                                static_cast<std::int16_t>(dx),
                                                static_cast<std::int16_t>(dy)});
                }
            std::stable_sort(
                sub_offsets_.begin() + static_cast<std::ptrdiff_t>(first), sub_offsets_.end(),
                [](const SubOffset& a, const SubOffset& b) { return a.lower2 < b.lower2; });
            bin_end_[static_cast<std::size_t>(by * nb + bx)] = sub_offsets_.size();
        }
    // Term table in u = d^2. The term f(u) = log(z_hit e^{-u/(2 sigma^2)} + c) has
    // |f''| <= kk^2 / 4 with kk = 1/(2 sigma^2), so linear interpolation with step h errs by at
    // most h^2 kk^2 / 32; pick h for kTableError.
    const double max2 = p_.max_corr_dist * p_.max_corr_dist;
    if (!(max2 > 0.0)) return;  // every term is the miss value
    const double kk = 1.0 / (2.0 * p_.std_hit * p_.std_hit);
    const double h = std::sqrt(32.0 * kTableError) / kk;
    const double n = std::ceil(max2 / h);
    if (n + 1.0 > static_cast<double>(kMaxTableSize)) return;  // exact terms instead
    const std::size_t size = static_cast<std::size_t>(n) + 1;
    const double step = max2 / static_cast<double>(size - 1);
    term_table_.resize(size);
    for (std::size_t i = 0; i < size; ++i)
        term_table_[i] = termAtDistance(std::sqrt(static_cast<double>(i) * step));
    inv_table_step_ = 1.0 / step;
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
        const double sx = r * std::cos(a), sy = r * std::sin(a);
        pts.x.push_back(scan.sensor_pose.x + cs * sx - ss * sy);
        pts.y.push_back(scan.sensor_pose.y + ss * sx + cs * sy);
    }
    return pts;
}

double LikelihoodField::termAtSquaredDistance(double d2) const {
    if (term_table_.empty()) return termAtDistance(std::sqrt(d2));
    const double t = d2 * inv_table_step_;
    const double last = static_cast<double>(term_table_.size() - 1);
    if (!(t < last)) return miss_term_;
    const std::size_t i = static_cast<std::size_t>(t);
    const double f = t - static_cast<double>(i);
    return term_table_[i] + f * (term_table_[i + 1] - term_table_[i]);
}

double LikelihoodField::pointTermSubcell(const map::TiledGrid& grid, double wx, double wy) const {
    // E2 with d_k the distance from the point itself to the nearest occupied cell centre.
    const int cx = grid.cellX(wx), cy = grid.cellY(wy);
    // The point relative to its cell's centre, in cells, in [-0.5, 0.5).
    const double fx = wx * inv_resolution_ - cx - 0.5, fy = wy * inv_resolution_ - cy - 0.5;
    const int nb = sub_bins_;
    const int bx = std::clamp(static_cast<int>((fx + 0.5) * nb), 0, nb - 1);
    const int by = std::clamp(static_cast<int>((fy + 0.5) * nb), 0, nb - 1);
    const std::size_t bin = static_cast<std::size_t>(by * nb + bx);
    const SubOffset* o = sub_offsets_.data() + (bin == 0 ? 0 : bin_end_[bin - 1]);
    const SubOffset* const end = sub_offsets_.data() + bin_end_[bin];
    // Phase 1: the first occupied cell in bound order (lookups only, as in the centre path).
    for (;; ++o) {
        if (o == end) return miss_term_;
        const int x = cx + o->dx, y = cy + o->dy;
        const map::TiledGrid::Tile* t = grid.tileOf(x, y);
        if (t && t->cells[map::TiledGrid::index(x, y)] > 0) break;
    }
    double ex = o->dx - fx, ey = o->dy - fy;
    double best2 = ex * ex + ey * ey;
    // Phase 2: a later offset can still be nearer while its bound is below the best so far.
    for (++o; o != end; ++o) {
        if (o->lower2 >= best2) break;
        ex = o->dx - fx;
        ey = o->dy - fy;
        const double e2 = ex * ex + ey * ey;
        if (e2 >= best2) continue;  // cheaper than the cell lookup
        const int x = cx + o->dx, y = cy + o->dy;
        const map::TiledGrid::Tile* t = grid.tileOf(x, y);
        if (t && t->cells[map::TiledGrid::index(x, y)] > 0) best2 = e2;
    }
    if (best2 >= limit2_cells_) return miss_term_;
    return termAtSquaredDistance(best2 * resolution_ * resolution_);
}

double LikelihoodField::pointTerm(const map::TiledGrid& grid, double wx, double wy) const {
    if (p_.subcell) return pointTermSubcell(grid, wx, wy);
    const int cx = grid.cellX(wx), cy = grid.cellY(wy);
    for (const Offset& o : offsets_) {
        const int x = cx + o.dx, y = cy + o.dy;
        const map::TiledGrid::Tile* t = grid.tileOf(x, y);
        if (t && t->cells[map::TiledGrid::index(x, y)] > 0) return o.term;
    }
    return miss_term_;
}

double LikelihoodField::logLikelihood(const map::TiledGrid& grid, const ScanPoints& points,
                                      const Pose2& pose) const {
    const double c = std::cos(pose.theta), s = std::sin(pose.theta);
    double sum = 0.0;
    for (std::size_t k = 0; k < points.size(); ++k) {
        const double wx = pose.x + c * points.x[k] - s * points.y[k];
        const double wy = pose.y + s * points.x[k] + c * points.y[k];
        sum += pointTerm(grid, wx, wy);
    }
    return p_.lambda * sum;
}

}  // namespace rbpf::filter
