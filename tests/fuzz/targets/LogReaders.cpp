// Fuzz targets for the log readers: the bytes as a file, opened and read to the end the way
// `rbpf map` reads a log (io::openSource, which detects the format by content and extension).
#include "Targets.h"

#include <rbpf/core/Errors.h>
#include <rbpf/io/Source.h>

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>

namespace rbpf::fuzz {

void require(bool ok, const char* what) {
    if (ok) return;
    std::fprintf(stderr, "fuzz invariant broken: %s\n", what);
    std::abort();
}

std::string writeInputFile(const void* data, std::size_t size, const char* suffix) {
    const char* dir = std::getenv("TMPDIR");
    const std::string path = std::string(dir && *dir ? dir : "/tmp") + "/rbpf-fuzz-" +
                             std::to_string(::getpid()) + suffix;
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(static_cast<const char*>(data), static_cast<std::streamsize>(size));
    require(static_cast<bool>(out), "the input file could be written");
    return path;
}

namespace {

/// What every Step a source returns must satisfy (io/Source.h, io/Scan.h).
void checkStep(const io::Step& step, std::size_t expected_index) {
    require(step.index == expected_index, "steps are numbered in order");
    require(std::isfinite(step.timestamp), "step time is finite");
    require(std::isfinite(step.odometry.x) && std::isfinite(step.odometry.y) &&
                std::isfinite(step.odometry.theta),
            "odometry is finite");
    const io::Scan& scan = step.scan;
    require(scan.valid.size() == scan.ranges.size(), "one validity flag per beam");
    require(std::isfinite(scan.angle_min) && std::isfinite(scan.angle_increment),
            "beam angles are finite");
    // A valid beam: finite, not negative, within what any sensor reaches (InputLimits), and
    // short of the sensor's own maximum when the log gives one.
    const io::InputLimits limits;
    for (std::size_t k = 0; k < scan.size(); ++k) {
        if (!scan.valid[k]) continue;
        const float r = scan.ranges[k];
        const bool ok = std::isfinite(r) && r >= 0.0f && r <= limits.max_range &&
                        (!(scan.max_range > 0.0f) || r <= scan.max_range);
        if (!ok)
            std::fprintf(stderr, "beam %zu: range %g, sensor maximum %g\n", k, r, scan.max_range);
        require(ok, "a valid beam's range is finite and within the sensor's range");
    }
}

int readLog(const std::uint8_t* data, std::size_t size, const char* extension) {
    const std::string path = writeInputFile(data, size, extension);
    io::SourceOptions options;
    options.warn = [](const std::string&) {};
    try {
        auto source = io::openSource(path, options);
        std::size_t index = 0;
        while (auto step = source->next()) {
            checkStep(*step, index++);
            const double p = source->progress();
            require(p >= 0.0 && p <= 1.0, "progress is a fraction");
        }
    } catch (const IoError&) {
        // A corrupt log, named with its file and line: the documented rejection.
    } catch (const ConfigError&) {
    }
    return 0;
}

}  // namespace

int carmenReader(const std::uint8_t* data, std::size_t size) { return readLog(data, size, ".clf"); }

int rawlogReader(const std::uint8_t* data, std::size_t size) {
    return readLog(data, size, ".rawlog");
}

}  // namespace rbpf::fuzz
