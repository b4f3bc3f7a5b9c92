#include <rbpf/core/Errors.h>
#include <rbpf/core/ThreadPool.h>
#include <rbpf/eval/Ate.h>
#include <rbpf/eval/TrajectoryIO.h>
#include <rbpf/export/MapFigure.h>
#include <rbpf/export/MapImage.h>
#include <rbpf/export/MrptMapFiles.h>
#include <rbpf/export/OctomapExport.h>
#include <rbpf/export/TrajectoryWriter.h>
#include <rbpf/run/MapOutputs.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

namespace rbpf::run {

namespace fs = std::filesystem;

void writeTextFile(const std::string& path, const std::string& text) {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out << text;
    out.flush();
    if (!out) throw IoError(path + ": cannot write file");
}

namespace {

/// map-figure.png: the map, the best path and, when given, the reference aligned to it by the
/// SE(2) fit `rbpf eval` scores with.
void writeFigure(const std::string& path, const filter::Snapshot& final_state,
                 const exporter::GreyImage& grey, const MapConfig& config,
                 const std::string& input) {
    exporter::MapFigureInput figure;
    figure.grid = final_state.map.get();
    figure.grey = &grey;
    figure.title = fs::path(input).filename().string();
    for (const auto& p : final_state.best_path) figure.trajectory.push_back(p.pose);
    if (!config.reference.empty()) {
        const auto reference = eval::readTrajectory(config.reference);
        const auto ate = eval::computeAte(final_state.best_path, reference);
        if (ate.matched >= 2) {
            const Pose2 to_map = ate.alignment.inverse();
            for (const auto& p : reference) figure.reference.push_back(to_map.oplus(p.pose));
            char label[96];
            std::snprintf(label, sizeof label, "reference (aligned, ATE %.3f m)", ate.rmse);
            figure.reference_label = label;
        }
    }
    exporter::writeMapFigure(figure, path);
}

}  // namespace

void writeMapOutputs(const std::string& dir, const filter::Snapshot& final_state,
                     const RunRecord& record, const MapConfig& config, const std::string& input,
                     unsigned threads) {
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec || !fs::is_directory(dir))
        throw IoError(dir + ": cannot create output folder" + (ec ? ": " + ec.message() : ""));
    const auto file = [&](const char* name) { return (fs::path(dir) / name).string(); };

    if (!final_state.map) throw RuntimeError("the engine's final snapshot has no map");
    const auto& grid = *final_state.map;
    // Every file is tried: one that cannot be written (a map too large for OctoMap's key range, a
    // full disk part-way) does not cost the others; the failures are reported together.
    std::string message;
    // No more threads than the first batch below has files.
    ThreadPool pool(std::min(ThreadPool::resolve(threads), 8u));
    const auto writeAll = [&](const std::vector<std::function<void()>>& writes) {
        std::vector<std::string> failures(writes.size());
        pool.forEach(writes.size(), [&](std::size_t i) {
            try {
                writes[i]();
            } catch (const IoError& e) {
                failures[i] = e.what();
            } catch (const ConfigError& e) {
                failures[i] = e.what();
            }
        });
        for (const std::string& f : failures)
            if (!f.empty()) message += (message.empty() ? "" : "; ") + f;
    };

    // map.png, map.pgm and map-figure.png draw the same grey levels: rasterized once (a large
    // outdoor map's image is tens of MB) and freed before map.bt and map.gridmap are written, so
    // that one copy of the map's cells at a time is held beside the grid, whatever the thread
    // count.
    {
        const exporter::GreyImage grey = exporter::rasterizeMap(grid);
        std::vector<std::function<void()>> writes;
        writes.emplace_back([&] { exporter::writeMapPng(grey, file("map.png")); });
        writes.emplace_back(
            [&] { exporter::writeMapPgmYaml(grey, grid, file("map.pgm"), file("map.yaml")); });
        writes.emplace_back(
            [&] { writeFigure(file("map-figure.png"), final_state, grey, config, input); });
        // The final path pairs with the scans when it has one pose per step (every filter's).
        if (final_state.best_path.size() == record.observations.size())
            writes.emplace_back([&] {
                exporter::writeSimplemap(final_state.best_path, record.observations,
                                         file("map.simplemap"));
            });
        writes.emplace_back(
            [&] { exporter::writeTrajectory(file("trajectory.txt"), final_state.best_path); });
        writes.emplace_back(
            [&] { exporter::writeTum(file("trajectory.tum"), final_state.best_path); });
        writes.emplace_back(
            [&] { exporter::writeTrajectory(file("trajectory-online.txt"), record.online); });
        writes.emplace_back(
            [&] { exporter::writeTrajectory(file("odometry.txt"), record.odometry); });
        writeAll(writes);
    }
    // map.bt and map.gridmap each build a structure of the whole map of their own (OctoMap's
    // columns, MRPT's grid): one at a time.
    if (config.write_octomap)
        writeAll({[&] {
            exporter::OctomapParams octo;
            octo.column_height = config.octomap_height;
            exporter::writeOctomap(grid, file("map.bt"), octo);
        }});
    writeAll({[&] { exporter::writeGridmap(grid, file("map.gridmap")); }});
    if (!message.empty()) throw IoError(message);
}

}  // namespace rbpf::run
