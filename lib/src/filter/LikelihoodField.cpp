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

bool isOccupied(const map::TiledGrid& grid, int x, int y) {
    const map::TiledGrid::Tile* t = grid.tileOf(x, y);
    return t && t->cells[map::TiledGrid::index(x, y)] > 0;
}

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
    if (p_.subcell || p_.hit_means) buildSubcell();
}

void LikelihoodField::buildSubcell() {
    // Each cell is split into sub_bins_ x sub_bins_ bins, each with its own offset list sorted
    // by a lower bound of the distance from any point of the bin to the target in the offset
    // cell: its centre (subcell), or anywhere in it (hit_means: the endpoint mean lies in the
    // cell). The bound is the distance between the two boxes. Finer bins stop the search
    // sooner; huge radii (over 64 cells) get one bin so the lists stay small.
    const double r_cells = p_.max_corr_dist / resolution_;
    limit2_cells_ = r_cells * r_cells;
    sub_bins_ = r_cells <= 64.0 ? kMaxSubBins : 1;
    const int nb = sub_bins_;
    const double half = 0.5 / nb + (p_.hit_means ? 0.5 : 0.0);  // bin + target half-widths
    const int k = static_cast<int>(std::ceil(r_cells + 1.5));
    for (int by = 0; by < nb; ++by)
        for (int bx = 0; bx < nb; ++bx) {
            const double bcx = (bx + 0.5) / nb - 0.5, bcy = (by + 0.5) / nb - 0.5;
            const std::size_t first = sub_offsets_.size();
            for (int dy = -k; dy <= k; ++dy)
                for (int dx = -k; dx <= k; ++dx) {
                    const double gx = std::max(0.0, std::abs(dx - bcx) - half - 1e-9);
                    const double gy = std::max(0.0, std::abs(dy - bcy) - half - 1e-9);
                    const double lower2 = gx * gx + gy * gy;
                    // Rounded down to float so that it stays a lower bound.
                    const float lower2f = std::nextafter(static_cast<float>(lower2), 0.0f);
                    if (lower2 < limit2_cells_)
                        sub_offsets_.push_back({std::max(lower2f, 0.0f),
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
        const double ca = std::cos(a), sa = std::sin(a);
        const double sx = r * ca, sy = r * sa;
        pts.x.push_back(scan.sensor_pose.x + cs * sx - ss * sy);
        pts.y.push_back(scan.sensor_pose.y + ss * sx + cs * sy);
        if (p_.free_check) {
            const double rf = r - std::sqrt(2.0) * resolution_;
            const double fx = rf * ca, fy = rf * sa;
            pts.free_x.push_back(scan.sensor_pose.x + cs * fx - ss * fy);
            pts.free_y.push_back(scan.sensor_pose.y + ss * fx + cs * fy);
        }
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

double LikelihoodField::pointTermSubcell(const map::TiledGrid& grid, double wx, double wy,
                                         const FreeCell* free) const {
    // E2 with d_k the distance from the point itself to the nearest occupied cell's centre, or
    // (hit_means) to the mean of the endpoints that fell in it.
    const int cx = grid.cellX(wx), cy = grid.cellY(wy);
    // The point relative to its cell's centre, in cells, in [-0.5, 0.5).
    const double fx = wx * inv_resolution_ - cx - 0.5, fy = wy * inv_resolution_ - cy - 0.5;
    const int nb = sub_bins_;
    const int bx = std::clamp(static_cast<int>((fx + 0.5) * nb), 0, nb - 1);
    const int by = std::clamp(static_cast<int>((fy + 0.5) * nb), 0, nb - 1);
    const std::size_t bin = static_cast<std::size_t>(by * nb + bx);
    const SubOffset* o = sub_offsets_.data() + (bin == 0 ? 0 : bin_end_[bin - 1]);
    const SubOffset* const end = sub_offsets_.data() + bin_end_[bin];
    const bool means = p_.hit_means;
    // Squared distance (cells^2) from the point to the target of an occupied offset cell.
    const auto distance2 = [&](const SubOffset& off) {
        double tx = off.dx, ty = off.dy;  // the cell's centre, relative to the point's cell centre
        if (means) {
            const int x = cx + off.dx, y = cy + off.dy;
            const map::TiledGrid::MeanTile* mt = grid.meanTileOf(x, y);
            const map::TiledGrid::HitMean* m =
                mt ? &mt->cells[map::TiledGrid::index(x, y)] : nullptr;
            if (m && m->n > 0) {  // else (a cell marked by hand) its centre
                tx += m->x - 0.5;
                ty += m->y - 0.5;
            }
        }
        const double ex = tx - fx, ey = ty - fy;
        return ex * ex + ey * ey;
    };
    const auto occupied = [&](const SubOffset& off) {
        return isOccupied(grid, cx + off.dx, cy + off.dy) &&
               !(free && isOccupied(grid, free->x + off.dx, free->y + off.dy));
    };
    // Phase 1: the first occupied cell in bound order (lookups only, as in the centre path).
    for (;; ++o) {
        if (o == end) return miss_term_;
        if (occupied(*o)) break;
    }
    double best2 = distance2(*o);
    // Phase 2: a later offset can still be nearer while its bound is below the best so far.
    for (++o; o != end; ++o) {
        if (o->lower2 >= best2) break;
        if (!occupied(*o)) continue;
        best2 = std::min(best2, distance2(*o));
    }
    if (best2 >= limit2_cells_) return miss_term_;
    return termAtSquaredDistance(best2 * resolution_ * resolution_);
}

double LikelihoodField::pointTermCentre(const map::TiledGrid& grid, double wx, double wy,
                                        const FreeCell* free) const {
    const int cx = grid.cellX(wx), cy = grid.cellY(wy);
    for (const Offset& o : offsets_) {
        if (!isOccupied(grid, cx + o.dx, cy + o.dy)) continue;
        if (free && isOccupied(grid, free->x + o.dx, free->y + o.dy)) continue;
        return o.term;
    }
    return miss_term_;
}

double LikelihoodField::term(const map::TiledGrid& grid, double wx, double wy,
                             const FreeCell* free) const {
    if (p_.subcell || p_.hit_means) return pointTermSubcell(grid, wx, wy, free);
    return pointTermCentre(grid, wx, wy, free);
}

double LikelihoodField::pointTerm(const map::TiledGrid& grid, double wx, double wy) const {
    return term(grid, wx, wy, nullptr);
}

double LikelihoodField::pointTerm(const map::TiledGrid& grid, const ScanPoints& points,
                                  std::size_t k, const Pose2& pose, double c, double s) const {
    const double wx = pose.x + c * points.x[k] - s * points.y[k];
    const double wy = pose.y + s * points.x[k] + c * points.y[k];
    FreeCell cell{};
    const FreeCell* free = nullptr;
    if (p_.free_check && k < points.free_x.size()) {
        cell.x = grid.cellX(pose.x + c * points.free_x[k] - s * points.free_y[k]);
        cell.y = grid.cellY(pose.y + s * points.free_x[k] + c * points.free_y[k]);
        free = &cell;
    }
    return term(grid, wx, wy, free);
}

double LikelihoodField::logLikelihood(const map::TiledGrid& grid, const ScanPoints& points,
                                      const Pose2& pose) const {
    const double c = std::cos(pose.theta), s = std::sin(pose.theta);
    double sum = 0.0;
    if (!p_.subcell && !p_.hit_means && !p_.free_check) {
        // MRPT's field, the default: the hottest loop of every filter, kept free of the options.
        for (std::size_t k = 0; k < points.size(); ++k) {
            const double wx = pose.x + c * points.x[k] - s * points.y[k];
            const double wy = pose.y + s * points.x[k] + c * points.y[k];
            sum += pointTermCentre(grid, wx, wy, nullptr);
        }
    } else {
        for (std::size_t k = 0; k < points.size(); ++k)
            sum += pointTerm(grid, points, k, pose, c, s);
    }
    return p_.lambda * sum;
}

}  // namespace rbpf::filter
