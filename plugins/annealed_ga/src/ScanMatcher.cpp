#include <rbpf/annealed_ga/ScanMatcher.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace rbpf::annealed_ga {

double ScanMatcher::quality(const filter::LikelihoodField& field, const map::TiledGrid& grid,
                            const filter::ScanPoints& points, const Pose2& pose) {
    if (points.size() == 0) return 0.0;
    const auto& lp = field.params();
    const double floor_term = lp.z_random / lp.z_max;
    std::vector<double> terms;
    field.pointTerms(grid, points, pose, terms);
    double sum = 0.0;
    for (const double term : terms) {
        // E2 term = log(z_hit k + z_rand / z_max): solve for the kernel k in [0, 1].
        const double kernel = lp.z_hit > 0.0 ? (std::exp(term) - floor_term) / lp.z_hit : 0.0;
        sum += std::clamp(kernel, 0.0, 1.0);
    }
    return sum / static_cast<double>(points.size());
}

MatchResult ScanMatcher::match(const filter::LikelihoodField& field, const map::TiledGrid& grid,
                               const filter::ScanPoints& points, const Pose2& start,
                               const std::function<double(const Pose2&)>& prior) const {
    // A pose's score from its log-likelihood l: l, plus the prior when there is one.
    const auto score = [&](const Pose2& x, double l) { return prior ? l + prior(x) : l; };
    MatchResult r;
    Pose2 current = start;
    double current_score = score(current, field.logLikelihood(grid, points, current));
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
        // The four translations' likelihoods in one pass (LikelihoodField::logLikelihoodOfSteps),
        // then the two turns.
        std::array<double, 4> steps;
        field.logLikelihoodOfSteps(grid, points, current, ldelta, steps);
        const Pose2 moves[6] = {{current.x + ldelta, current.y, current.theta},
                                {current.x - ldelta, current.y, current.theta},
                                {current.x, current.y + ldelta, current.theta},
                                {current.x, current.y - ldelta, current.theta},
                                {current.x, current.y, wrapAngle(current.theta + adelta)},
                                {current.x, current.y, wrapAngle(current.theta - adelta)}};
        for (int i = 0; i < 6; ++i) {
            const Pose2& cand = moves[i];
            const double l = i < 4 ? steps[static_cast<std::size_t>(i)]
                                   : field.logLikelihood(grid, points, cand);
            const double s = score(cand, l);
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
