#include <rbpf/core/Errors.h>
#include <rbpf/filter/LikelihoodField.h>

#include <algorithm>
#include <cmath>
#include <tuple>

namespace rbpf::filter {

namespace {

bool isOccupied(const map::TiledGrid& grid, int x, int y) {
    const map::TiledGrid::Tile* t = grid.tileOf(x, y);
    return t && t->cells[map::TiledGrid::index(x, y)] > 0;
}

}  // namespace

LikelihoodField::LikelihoodField(const LikelihoodParams& params, double resolution) : p_(params) {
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

double LikelihoodField::pointTerm(const map::TiledGrid& grid, double wx, double wy) const {
    const int cx = grid.cellX(wx), cy = grid.cellY(wy);
    for (const Offset& o : offsets_)
        if (isOccupied(grid, cx + o.dx, cy + o.dy)) return o.term;
    return miss_term_;
}

double LikelihoodField::pointTerm(const map::TiledGrid& grid, const ScanPoints& points,
                                  std::size_t k, const Pose2& pose, double c, double s) const {
    return pointTerm(grid, pose.x + c * points.x[k] - s * points.y[k],
                     pose.y + s * points.x[k] + c * points.y[k]);
}

double LikelihoodField::logLikelihood(const map::TiledGrid& grid, const ScanPoints& points,
                                      const Pose2& pose) const {
    // The hottest loop of every filter.
    const double c = std::cos(pose.theta), s = std::sin(pose.theta);
    double sum = 0.0;
    for (std::size_t k = 0; k < points.size(); ++k)
        sum += pointTerm(grid, pose.x + c * points.x[k] - s * points.y[k],
                         pose.y + s * points.x[k] + c * points.y[k]);
    return p_.lambda * sum;
}

}  // namespace rbpf::filter
