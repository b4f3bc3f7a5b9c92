#include <rbpf/core/Errors.h>
#include <rbpf/export/MapImage.h>
#include <rbpf/export/MrptMapFiles.h>
#include <rbpf/export/OctomapExport.h>
#include <rbpf/export/TrajectoryWriter.h>
#include <rbpf/run/MapOutputs.h>

#include <filesystem>
#include <fstream>

namespace rbpf::run {

namespace fs = std::filesystem;

void writeTextFile(const std::string& path, const std::string& text) {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out << text;
    out.flush();
    if (!out) throw IoError(path + ": cannot write file");
}

void writeMapOutputs(const std::string& dir, const filter::Snapshot& final_state,
                     const RunRecord& record, const MapConfig& config) {
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec || !fs::is_directory(dir))
        throw IoError(dir + ": cannot create output folder" + (ec ? ": " + ec.message() : ""));
    const auto file = [&](const char* name) { return (fs::path(dir) / name).string(); };

    if (!final_state.map) throw RuntimeError("the engine's final snapshot has no map");
    exporter::writeMapPng(*final_state.map, file("map.png"));
    exporter::writeMapPgmYaml(*final_state.map, file("map.pgm"), file("map.yaml"));
    if (config.write_octomap) {
        exporter::OctomapParams octo;
        octo.column_height = config.octomap_height;
        exporter::writeOctomap(*final_state.map, file("map.bt"), octo);
    }
    exporter::writeGridmap(*final_state.map, file("map.gridmap"));
    // The final path pairs with the scans when it has one pose per step (every filter's does).
    if (final_state.best_path.size() == record.observations.size())
        exporter::writeSimplemap(final_state.best_path, record.observations, file("map.simplemap"));
    exporter::writeTrajectory(file("trajectory.txt"), final_state.best_path);
    exporter::writeTum(file("trajectory.tum"), final_state.best_path);
    exporter::writeTrajectory(file("trajectory-online.txt"), record.online);
    exporter::writeTrajectory(file("odometry.txt"), record.odometry);
}

}  // namespace rbpf::run
