#include "PeerRun.h"

#include <rbpf/core/Errors.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

namespace rbpf::bench {

namespace fs = std::filesystem;

namespace {

void replaceAll(std::string& text, const std::string& from, const std::string& to) {
    for (std::size_t at = text.find(from); at != std::string::npos;
         at = text.find(from, at + to.size()))
        text.replace(at, from.size(), to);
}

/// The numbers of each line of a whitespace table, '%' lines (rbpf-slam's headers) skipped;
/// each line must have at least `columns` numbers.
std::vector<std::vector<double>> readTable(const std::string& path, std::size_t columns) {
    std::ifstream in(path);
    if (!in) throw IoError(path + ": cannot read (did the peer write it?)");
    std::vector<std::vector<double>> rows;
    std::size_t line_no = 0;
    for (std::string line; std::getline(in, line);) {
        ++line_no;
        if (line.empty() || line[0] == '%') continue;
        std::istringstream fields(line);
        std::vector<double> row;
        for (double v; fields >> v;) row.push_back(v);
        if (row.size() < columns || !fields.eof())
            throw IoError::at(
                path, line_no,
                "expected " + std::to_string(columns) + " numbers, got '" + line + "'");
        rows.push_back(std::move(row));
    }
    return rows;
}

}  // namespace

std::string fillPeerConfig(std::string text, std::size_t particles, std::uint64_t seed,
                           const std::string& out_dir) {
    replaceAll(text, "@PARTICLES@", std::to_string(particles));
    replaceAll(text, "@SEED@", std::to_string(seed));
    replaceAll(text, "@OUT@", out_dir);
    return text;
}

void writePeerFigures(const std::string& run_dir, double wall_s, double cpu_s,
                      double peak_rss_bytes) {
    nlohmann::json j;
    j["totals"]["wall_seconds"] = wall_s;
    j["totals"]["cpu_seconds"] = cpu_s;
    j["totals"]["peak_rss_bytes"] = peak_rss_bytes;
    const std::string path = (fs::path(run_dir) / "peer.json").string();
    std::ofstream out(path);
    out << j.dump(2) << "\n";
    if (!out) throw IoError(path + ": cannot write");
}

double convertPeerOutput(const std::string& output_dir, const std::string& trajectory_file) {
    const fs::path dir(output_dir);
    const auto path = readTable((dir / "log_estimated_path.txt").string(), 8);
    std::ofstream out(trajectory_file);
    for (const auto& r : path) {
        char line[160];
        std::snprintf(line, sizeof line, "%.6f %.9g %.9g %.9g\n", r[7], r[1], r[2], r[4]);
        out << line;
    }
    if (!out) throw IoError(trajectory_file + ": cannot write");
    const auto times = readTable((dir / "log_times.txt").string(), 2);
    if (times.empty()) throw IoError((dir / "log_times.txt").string() + ": no steps");
    double sum = 0.0;
    for (const auto& r : times) sum += r[1];
    return sum / static_cast<double>(times.size());
}

}  // namespace rbpf::bench
