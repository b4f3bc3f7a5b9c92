#include <rbpf/annealed_ga/ScanMatcher.h>

#include <algorithm>
#include <cmath>

namespace rbpf::annealed_ga {

double ScanMatcher::quality(const filter::LikelihoodField& field, const map::TiledGrid& grid,
                            const filter::ScanPoints& points, const Pose2& pose) {
    if (points.size() == 0) return 0.0;
    const auto& lp = field.params();
    const double floor_term = lp.z_random / lp.z_max;
    const double c = std::cos(pose.theta), s = std::sin(pose.theta);
    double sum = 0.0;
    for (std::size_t k = 0; k < points.size(); ++k) {
        // E2 term = log(z_hit k + z_rand / z_max): solve for the kernel k in [0, 1].
        const double term = field.pointTerm(grid, points, k, pose, c, s);
        const double kernel = lp.z_hit > 0.0 ? (std::exp(term) - floor_term) / lp.z_hit : 0.0;
        sum += std::clamp(kernel, 0.0, 1.0);
    }
    return sum / static_cast<double>(points.size());
}

MatchResult ScanMatcher::match(const filter::LikelihoodField& field, const map::TiledGrid& grid,
                               const filter::ScanPoints& points, const Pose2& start,
                               const std::function<double(const Pose2&)>& prior) const {
    const auto score = [&](const Pose2& x) {
        const double l = field.logLikelihood(grid, points, x);
        return prior ? l + prior(x) : l;
    };
    MatchResult r;
    Pose2 current = start;
    double current_score = score(current);
    r.evaluations = 1;
    double ldelta = lstep_, adelta = astep_;
    int refinement = 0;
    int climbs = 0;
    constexpr int kMaxClimbs = 200;  // a bound on the walk; never reached on real maps
    // E5: try the 6 axis moves from the current pose and take the best strict improvement; with
    // no improvement halve both steps, until `iterations_` halvings have found nothing better.
    while (true) {
        Pose2 best = current;
        double best_score = current_score;
        const Pose2 moves[6] = {{ldelta, 0, 0},  {-ldelta, 0, 0}, {0, ldelta, 0},
                                {0, -ldelta, 0}, {0, 0, adelta},  {0, 0, -adelta}};
        for (const Pose2& m : moves) {
            const Pose2 cand{current.x + m.x, current.y + m.y, wrapAngle(current.theta + m.theta)};
            const double s = score(cand);
            ++r.evaluations;
            if (s > best_score) {
                best_score = s;
                best = cand;
            }
        }
        if (best_score > current_score && climbs++ < kMaxClimbs) {
            current = best;
            current_score = best_score;
            continue;
        }
        if (refinement >= iterations_) break;
        ++refinement;
        ldelta *= 0.5;
        adelta *= 0.5;
    }
    r.pose = current;
    r.log_l = prior ? field.logLikelihood(grid, points, current) : current_score;
    r.quality = quality(field, grid, points, current);
    return r;
}

}  // namespace rbpf::annealed_ga
