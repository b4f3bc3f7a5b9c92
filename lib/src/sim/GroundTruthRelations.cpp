#include <rbpf/sim/GroundTruthRelations.h>

#include <rbpf/core/Errors.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <unordered_map>

namespace rbpf::sim {

std::vector<eval::Relation> localRelations(const std::vector<TimedPose>& truth,
                                           const std::vector<std::size_t>& offsets) {
    std::vector<eval::Relation> out;
    for (std::size_t i = 0; i < truth.size(); ++i)
        for (const std::size_t k : offsets)
            if (k > 0 && i + k < truth.size())
                out.push_back(
                    {truth[i].t, truth[i + k].t, truth[i + k].pose.ominus(truth[i].pose)});
    return out;
}

std::vector<eval::Relation> loopRelations(const std::vector<TimedPose>& truth, double max_distance,
                                          std::size_t min_gap, std::size_t max_count) {
    // Hash positions into cells of max_distance: a partner lies in the 3 x 3 neighbourhood.
    const auto key = [&](double x, double y) {
        const auto cx = static_cast<std::int64_t>(std::floor(x / max_distance));
        const auto cy = static_cast<std::int64_t>(std::floor(y / max_distance));
        return std::pair{cx, cy};
    };
    struct Hash {
        std::size_t operator()(const std::pair<std::int64_t, std::int64_t>& k) const {
            return std::hash<std::int64_t>()(k.first * 73856093 ^ k.second * 19349663);
        }
    };
    std::unordered_map<std::pair<std::int64_t, std::int64_t>, std::vector<std::size_t>, Hash> cells;
    for (std::size_t i = 0; i < truth.size(); ++i)
        cells[key(truth[i].pose.x, truth[i].pose.y)].push_back(i);
    std::vector<std::pair<std::size_t, std::size_t>> pairs;
    for (std::size_t i = 0; i < truth.size(); ++i) {
        const auto [cx, cy] = key(truth[i].pose.x, truth[i].pose.y);
        std::vector<std::size_t> partners;
        for (std::int64_t dy = -1; dy <= 1; ++dy)
            for (std::int64_t dx = -1; dx <= 1; ++dx) {
                const auto it = cells.find({cx + dx, cy + dy});
                if (it == cells.end()) continue;
                for (const std::size_t j : it->second)
                    if (j >= i + min_gap &&
                        std::hypot(truth[j].pose.x - truth[i].pose.x,
                                   truth[j].pose.y - truth[i].pose.y) < max_distance)
                        partners.push_back(j);
            }
        std::sort(partners.begin(), partners.end());
        for (const std::size_t j : partners) pairs.emplace_back(i, j);
    }
    const std::size_t cap = max_count ? max_count : truth.size();
    std::vector<eval::Relation> out;
    const double stride = pairs.size() > cap ? static_cast<double>(pairs.size()) / cap : 1.0;
    for (double f = 0.0; static_cast<std::size_t>(f) < pairs.size() && out.size() < cap;
         f += stride) {
        const auto [i, j] = pairs[static_cast<std::size_t>(f)];
        out.push_back({truth[i].t, truth[j].t, truth[j].pose.ominus(truth[i].pose)});
    }
    return out;
}

void writeRelations(const std::string& path, const std::vector<eval::Relation>& relations) {
    FILE* f = std::fopen(path.c_str(), "w");
    if (!f) throw IoError::at(path, 0, "cannot write relations file");
    bool ok = true;
    for (const auto& r : relations)
        ok = ok && std::fprintf(f, "%.6f %.6f %.6f %.6f 0 0 0 %.6f\n", r.t1, r.t2, r.delta.x,
                                r.delta.y, r.delta.theta) > 0;
    if (std::fclose(f) != 0 || !ok) throw IoError::at(path, 0, "cannot write relations file");
}

}  // namespace rbpf::sim
