#pragma once

#include <rbpf/filter/Snapshot.h>
#include <rbpf/run/MapConfig.h>
#include <rbpf/run/Runner.h>

#include <string>

namespace rbpf::run {

/// Writes the `rbpf map` output folder (created if missing): map.png, map.pgm + map.yaml,
/// map.bt (when config.write_octomap), map.gridmap and map.simplemap (MRPT's own files),
/// map-figure.png (titled with `input`'s file name, with config.reference when given),
/// trajectory.txt, trajectory.tum, trajectory-online.txt, odometry.txt. report.json is written
/// separately (buildReportJson). The files are written side by side on `threads` threads (0:
/// one per core). Every file is tried; then throws IoError naming each file that could not be
/// written (or the reference that could not be read), one message after another, in the order
/// above whatever the thread count.
void writeMapOutputs(const std::string& dir, const filter::Snapshot& final_state,
                     const RunRecord& record, const MapConfig& config, const std::string& input,
                     unsigned threads);

/// Writes `text` to `path`, throwing IoError naming it on failure.
void writeTextFile(const std::string& path, const std::string& text);

}  // namespace rbpf::run
