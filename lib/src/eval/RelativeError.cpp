#include <rbpf/eval/RelativeError.h>
#include <rbpf/eval/TimeIndex.h>

#include <cmath>
#include <limits>

namespace rbpf::eval {

namespace {
// Two passes (mean, then squared deviations) to avoid the cancellation of E[x^2] - E[x]^2.
void meanAndStd(const std::vector<double>& v, double& mean, double& std_dev) {
    double sum = 0.0;
    for (const double x : v) sum += x;
    mean = sum / static_cast<double>(v.size());
    double sq = 0.0;
    for (const double x : v) sq += (x - mean) * (x - mean);
    std_dev = std::sqrt(sq / static_cast<double>(v.size()));
}
}  // namespace

Pose2 relationError(const Pose2& x_i, const Pose2& x_j, const Pose2& reference_delta) {
    // x_i^-1 (+) x_j is x_j (-) x_i, and d*^-1 (+) d is d (-) d*.
    const Pose2 d = x_j.ominus(x_i);
    return d.ominus(reference_delta);
}

RelativeErrorResult computeRelativeError(const std::vector<TimedPose>& estimate,
                                         const std::vector<Relation>& relations, double tolerance) {
    const TimeIndex index(estimate);
    RelativeErrorResult r;
    std::vector<double> trans, rot;
    constexpr double kDegPerRad = 57.295779513082320876;  // 180 / pi
    for (const Relation& rel : relations) {
        const auto i = index.nearest(rel.t1, tolerance);
        const auto j = index.nearest(rel.t2, tolerance);
        if (!i || !j) {
            ++r.unmatched;
            continue;
        }
        if (index.countAt(estimate[*i].t) > 1 || index.countAt(estimate[*j].t) > 1) {
            ++r.ambiguous;
            continue;
        }
        const Pose2 e = relationError(estimate[*i].pose, estimate[*j].pose, rel.delta);
        trans.push_back(std::hypot(e.x, e.y));
        rot.push_back(std::fabs(e.theta) * kDegPerRad);
    }
    r.count = trans.size();
    if (r.count == 0) {
        const double nan = std::numeric_limits<double>::quiet_NaN();
        r.translation_mean = r.translation_std = r.rotation_mean_deg = r.rotation_std_deg = nan;
        return r;
    }
    meanAndStd(trans, r.translation_mean, r.translation_std);
    meanAndStd(rot, r.rotation_mean_deg, r.rotation_std_deg);
    return r;
}

}  // namespace rbpf::eval
