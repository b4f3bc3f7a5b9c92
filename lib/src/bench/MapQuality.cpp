#include <rbpf/bench/MapQuality.h>
#include <rbpf/core/Errors.h>
#include <rbpf/core/NumberText.h>
#include <rbpf/core/YamlFile.h>

#include <mrpt/containers/yaml.h>
#include <opencv2/imgcodecs.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

namespace rbpf::bench {

namespace {

double number(const mrpt::containers::yaml& doc, const std::string& key, const std::string& file) {
    if (!doc.has(key)) throw IoError(file + ": missing key '" + key + "'");
    const auto v = parseFinite(doc[key].as<std::string>());
    if (!v) throw IoError(file + ": key '" + key + "' is not a number");
    return *v;
}

// A mask of the cells within `r` (Chebyshev) of a set cell: two separable 1D max passes.
std::vector<std::uint8_t> dilate(const std::vector<std::uint8_t>& m, int w, int h, int r) {
    if (r <= 0) return m;
    std::vector<std::uint8_t> rows(m.size(), 0), out(m.size(), 0);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            if (!m[static_cast<std::size_t>(y * w + x)]) continue;
            for (int dx = std::max(0, x - r); dx <= std::min(w - 1, x + r); ++dx)
                rows[static_cast<std::size_t>(y * w + dx)] = 1;
        }
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            if (!rows[static_cast<std::size_t>(y * w + x)]) continue;
            for (int dy = std::max(0, y - r); dy <= std::min(h - 1, y + r); ++dy)
                out[static_cast<std::size_t>(dy * w + x)] = 1;
        }
    return out;
}

}  // namespace

TrinaryMap readMapYaml(const std::string& yaml_path) {
    const mrpt::containers::yaml doc = readYamlFile(yaml_path, "map YAML", true);
    if (!doc.isMap() || !doc.has("image")) throw IoError(yaml_path + ": missing key 'image'");
    TrinaryMap map;
    map.resolution = number(doc, "resolution", yaml_path);
    if (!(map.resolution > 0)) throw IoError(yaml_path + ": resolution must be > 0");
    if (!doc.has("origin") || !doc["origin"].isSequence() || doc["origin"].asSequence().size() < 2)
        throw IoError(yaml_path + ": origin must be [x, y, theta]");
    const auto& origin = doc["origin"].asSequence();
    const auto ox = parseFinite(origin[0].as<std::string>());
    const auto oy = parseFinite(origin[1].as<std::string>());
    if (!ox || !oy) throw IoError(yaml_path + ": origin must be [x, y, theta] numbers");
    map.origin_x = *ox;
    map.origin_y = *oy;
    const double occ =
        doc.has("occupied_thresh") ? number(doc, "occupied_thresh", yaml_path) : 0.65;
    const double fre = doc.has("free_thresh") ? number(doc, "free_thresh", yaml_path) : 0.196;
    const bool negate = doc.has("negate") && number(doc, "negate", yaml_path) != 0.0;

    std::filesystem::path image = doc["image"].as<std::string>();
    if (image.is_relative()) image = std::filesystem::path(yaml_path).parent_path() / image;
    const cv::Mat img = cv::imread(image.string(), cv::IMREAD_GRAYSCALE);
    if (img.empty()) throw IoError(image.string() + ": cannot read map image");
    map.width = img.cols;
    map.height = img.rows;
    map.cells.resize(static_cast<std::size_t>(map.width) * static_cast<std::size_t>(map.height));
    for (int r = 0; r < img.rows; ++r)
        for (int c = 0; c < img.cols; ++c) {
            // map_server: p_occ = (255 - grey) / 255, or grey / 255 when negated.
            const double g = img.at<std::uint8_t>(r, c) / 255.0;
            const double p = negate ? g : 1.0 - g;
            map.cells[static_cast<std::size_t>(r * img.cols + c)] =
                p > occ ? Cell::Occupied : (p < fre ? Cell::Free : Cell::Unknown);
        }
    return map;
}

MapQuality compareMaps(const TrinaryMap& estimate, const TrinaryMap& truth, const Pose2& alignment,
                       int tolerance_cells) {
    const int w = truth.width, h = truth.height;
    const std::size_t n = static_cast<std::size_t>(w) * static_cast<std::size_t>(h);
    std::vector<std::uint8_t> truth_occ(n, 0), moved(n, 0);
    MapQuality q;
    for (std::size_t i = 0; i < n; ++i)
        if (truth.cells[i] == Cell::Occupied) {
            truth_occ[i] = 1;
            ++q.truth_occupied;
        }
    const auto truth_near = dilate(truth_occ, w, h, tolerance_cells);

    std::size_t matched_est = 0;
    for (int r = 0; r < estimate.height; ++r)
        for (int c = 0; c < estimate.width; ++c) {
            if (estimate.at(r, c) != Cell::Occupied) continue;
            ++q.estimated_occupied;
            const Pose2 centre{
                estimate.origin_x + (c + 0.5) * estimate.resolution,
                estimate.origin_y + (estimate.height - 1 - r + 0.5) * estimate.resolution, 0.0};
            const Pose2 p = alignment.oplus(centre);
            const int tc = static_cast<int>(std::floor((p.x - truth.origin_x) / truth.resolution));
            const int trow_from_bottom =
                static_cast<int>(std::floor((p.y - truth.origin_y) / truth.resolution));
            const int tr = h - 1 - trow_from_bottom;
            if (tc < 0 || tc >= w || tr < 0 || tr >= h) continue;
            const std::size_t idx = static_cast<std::size_t>(tr * w + tc);
            moved[idx] = 1;
            if (truth_near[idx]) ++matched_est;
        }
    const auto moved_near = dilate(moved, w, h, tolerance_cells);
    std::size_t matched_truth = 0, free_cells = 0, false_occ = 0;
    for (std::size_t i = 0; i < n; ++i) {
        if (truth_occ[i] && moved_near[i]) ++matched_truth;
        if (truth.cells[i] == Cell::Free && !truth_near[i]) {
            ++free_cells;
            if (moved[i]) ++false_occ;
        }
    }
    const double nan = std::numeric_limits<double>::quiet_NaN();
    auto ratio = [nan](std::size_t a, std::size_t b) {
        return b ? static_cast<double>(a) / static_cast<double>(b) : nan;
    };
    q.precision = ratio(matched_est, q.estimated_occupied);
    q.recall = ratio(matched_truth, q.truth_occupied);
    q.f1 =
        (q.precision + q.recall > 0) ? 2 * q.precision * q.recall / (q.precision + q.recall) : nan;
    q.false_occupied_rate = ratio(false_occ, free_cells);
    return q;
}

}  // namespace rbpf::bench
