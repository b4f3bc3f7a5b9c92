#include <rbpf/eval/Ate.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace rbpf::eval {

Pose2 alignSE2(const std::vector<Pose2>& a, const std::vector<Pose2>& b) {
    if (a.size() != b.size()) throw std::invalid_argument("alignSE2: point sets differ in size");
    if (a.empty()) return {};
    Eigen::Vector2d mean_a = Eigen::Vector2d::Zero(), mean_b = Eigen::Vector2d::Zero();
    for (std::size_t i = 0; i < a.size(); ++i) {
        mean_a += Eigen::Vector2d(a[i].x, a[i].y);
        mean_b += Eigen::Vector2d(b[i].x, b[i].y);
    }
    mean_a /= static_cast<double>(a.size());
    mean_b /= static_cast<double>(b.size());
    // Cross-covariance H = sum (a_i - mean_a)(b_i - mean_b)^T. In 2D the rotation R(phi) that
    // maximises sum (b_i - mean_b) . R (a_i - mean_a) has the closed form
    // phi = atan2(H01 - H10, H00 + H11), the SVD (Kabsch/Umeyama) solution without reflection.
    Eigen::Matrix2d h = Eigen::Matrix2d::Zero();
    for (std::size_t i = 0; i < a.size(); ++i)
        h += (Eigen::Vector2d(a[i].x, a[i].y) - mean_a) *
             (Eigen::Vector2d(b[i].x, b[i].y) - mean_b).transpose();
    const double phi = std::atan2(h(0, 1) - h(1, 0), h(0, 0) + h(1, 1));
    const double c = std::cos(phi), s = std::sin(phi);
    // Translation maps the rotated centroid of a onto the centroid of b.
    return {mean_b.x() - (c * mean_a.x() - s * mean_a.y()),
            mean_b.y() - (s * mean_a.x() + c * mean_a.y()), phi};
}

AteResult computeAte(const std::vector<TimedPose>& estimate,
                     const std::vector<TimedPose>& reference, double tolerance) {
    AteResult r;
    const ReferencePairing pairing(reference, tolerance);
    r.reference_repeats = pairing.repeated();
    const std::vector<Match> matches = pairing.match(estimate);
    r.matched = matches.size();
    r.unmatched = estimate.size() - matches.size();
    if (matches.empty()) {
        r.rmse = r.mean = r.median = r.max = std::numeric_limits<double>::quiet_NaN();
        return r;
    }
    std::vector<Pose2> est, ref;
    est.reserve(matches.size());
    ref.reserve(matches.size());
    for (const Match& m : matches) {
        est.push_back(estimate[m.estimate].pose);
        ref.push_back(reference[m.reference].pose);
    }
    r.alignment = alignSE2(est, ref);

    r.indices.reserve(matches.size());
    r.errors.reserve(matches.size());
    r.heading_errors.reserve(matches.size());
    double sum = 0.0, sum_sq = 0.0;
    for (std::size_t i = 0; i < est.size(); ++i) {
        // Only the position of alignment (+) estimate matters here; its heading is not scored.
        const Pose2 moved = r.alignment.oplus(Pose2{est[i].x, est[i].y, 0.0});
        const double e = std::hypot(moved.x - ref[i].x, moved.y - ref[i].y);
        r.indices.push_back(matches[i].estimate);
        r.errors.push_back(e);
        r.heading_errors.push_back(wrapAngle(r.alignment.theta + est[i].theta - ref[i].theta));
        sum += e;
        sum_sq += e * e;
    }
    std::vector<double> errors = r.errors;
    const double n = static_cast<double>(errors.size());
    r.rmse = std::sqrt(sum_sq / n);
    r.mean = sum / n;
    r.max = *std::max_element(errors.begin(), errors.end());
    std::sort(errors.begin(), errors.end());
    const std::size_t mid = errors.size() / 2;
    r.median = errors.size() % 2 ? errors[mid] : 0.5 * (errors[mid - 1] + errors[mid]);
    return r;
}

}  // namespace rbpf::eval
