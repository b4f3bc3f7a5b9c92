#include <rbpf/eval/TimeIndex.h>

#include <algorithm>
#include <cmath>

namespace rbpf::eval {

TimeIndex::TimeIndex(const std::vector<TimedPose>& poses) {
    sorted_.reserve(poses.size());
    for (std::size_t i = 0; i < poses.size(); ++i) sorted_.emplace_back(poses[i].t, i);
    std::stable_sort(sorted_.begin(), sorted_.end(),
                     [](const auto& a, const auto& b) { return a.first < b.first; });
    for (std::size_t k = 0; k < sorted_.size(); ++k)
        if ((k > 0 && sorted_[k - 1].first == sorted_[k].first) ||
            (k + 1 < sorted_.size() && sorted_[k + 1].first == sorted_[k].first))
            ++repeated_;
}

std::size_t TimeIndex::countAt(double t) const {
    const auto less = [](const auto& e, double v) { return e.first < v; };
    const auto greater = [](double v, const auto& e) { return v < e.first; };
    return static_cast<std::size_t>(std::upper_bound(sorted_.begin(), sorted_.end(), t, greater) -
                                    std::lower_bound(sorted_.begin(), sorted_.end(), t, less));
}

std::optional<std::size_t> TimeIndex::nearest(double t, double tolerance) const {
    const auto after = std::lower_bound(sorted_.begin(), sorted_.end(), t,
                                        [](const auto& e, double v) { return e.first < v; });
    std::optional<std::size_t> best;
    double best_gap = tolerance;
    // The nearest is either the last entry before t or the first at or after it.
    if (after != sorted_.begin()) {
        const auto& before = *std::prev(after);
        if (t - before.first <= best_gap) {
            best_gap = t - before.first;
            best = before.second;
        }
    }
    if (after != sorted_.end() && after->first - t <= tolerance &&
        (!best || after->first - t < best_gap)) {
        best = after->second;
    }
    return best;
}

ReferencePairing::ReferencePairing(const std::vector<TimedPose>& reference, double tolerance)
    : reference_(reference), index_(reference), tolerance_(tolerance) {}

std::optional<std::size_t> ReferencePairing::find(std::size_t position, double t) const {
    if (pairing() == Pairing::Time) return index_.nearest(t, tolerance_);
    if (position < reference_.size() && std::fabs(reference_[position].t - t) <= tolerance_)
        return position;
    return std::nullopt;
}

std::vector<Match> ReferencePairing::match(const std::vector<TimedPose>& poses) const {
    std::vector<Match> matches;
    matches.reserve(poses.size());
    for (std::size_t i = 0; i < poses.size(); ++i)
        if (const auto j = find(i, poses[i].t)) matches.push_back({i, *j});
    return matches;
}

}  // namespace rbpf::eval
