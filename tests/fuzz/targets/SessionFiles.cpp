// Fuzz target for session files (run/SessionFile.h): the bytes as a file, read as
// `rbpf map --resume` reads one (zlib reads bytes that are not gzip as they are, so the fuzzer
// mutates the layout itself), the filter state read into a grid engine of the file's particle
// count, which then maps one more scan from the state it was given.
#include "Targets.h"

#include <rbpf/core/BinaryStream.h>
#include <rbpf/core/Errors.h>
#include <rbpf/filter/BasicFilter.h>
#include <rbpf/run/SessionFile.h>

#include <cmath>

namespace rbpf::fuzz {

namespace {

io::Step nextStep() {
    io::Step step;
    step.index = 1;
    step.timestamp = 1.0;
    step.odometry = {0.3, 0.1, 0.2};
    step.has_odometry = true;
    io::Scan& scan = step.scan;
    scan.timestamp = step.timestamp;
    scan.angle_min = -1.5f;
    scan.angle_increment = 0.05f;
    scan.max_range = 20.0f;
    for (int k = 0; k < 61; ++k) {
        scan.ranges.push_back(3.0f + 0.02f * static_cast<float>(k));
        scan.valid.push_back(k % 7 != 0);
    }
    return step;
}

}  // namespace

int sessionFile(const std::uint8_t* data, std::size_t size) {
    const std::string path = writeInputFile(data, size, ".rbpf-session");
    run::SessionFile saved;
    try {
        saved = run::readSessionFile(path);
    } catch (const IoError&) {
        return 0;  // not a session, cut short, of another format: named
    }
    require(saved.format == run::SessionFile::kFormat, "a file read has this rbpf's format");
    if (saved.particles == 0 || saved.particles > 64) return 0;  // the engine would refuse it
    filter::EngineConfig config;
    config.particles = saved.particles;
    config.seed = saved.seed;
    auto engine = filter::makeBasicEngine(config);
    BinaryReader in(saved.engine_state, path);
    try {
        engine->readState(in);
    } catch (const IoError&) {
        return 0;  // a corrupt state, named with its byte
    }
    try {
        const filter::StepStats stats = engine->process(nextStep());
        require(stats.particles == saved.particles, "the restored filter keeps its particles");
        require(std::isfinite(stats.best_pose.x) || std::isnan(stats.best_pose.x),
                "a pose is a number or NaN");
    } catch (const RuntimeError&) {
        // A restored map the scan would grow beyond max_map_extent: the engine's own error.
    }
    return 0;
}

}  // namespace rbpf::fuzz
