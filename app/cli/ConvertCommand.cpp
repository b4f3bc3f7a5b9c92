#include "Args.h"
#include "Commands.h"

#include <rbpf/core/Errors.h>
#include <rbpf/io/LogFormat.h>
#include <rbpf/io/RawlogWriter.h>
#include <rbpf/io/Source.h>

#include <cstdio>
#include <filesystem>

namespace rbpf::cli {

namespace {

io::RawlogLayout chooseLayout(const Args& args, io::LogFormat input) {
    if (const auto f = args.value("format")) {
        if (*f == "obs") return io::RawlogLayout::Observations;
        if (*f == "sf") return io::RawlogLayout::SensoryFrames;
        throw ConfigError("option --format: '" + *f + "' is not one of: obs, sf");
    }
    // Default: the other rawlog layout; CARMEN becomes the layout MRPT's own tools expect.
    return input == io::LogFormat::RawlogSensoryFrames ? io::RawlogLayout::Observations
                                                       : io::RawlogLayout::SensoryFrames;
}

constexpr const char* kConvertUsage = "usage: rbpf convert IN OUT [--format obs|sf]";

}  // namespace

int runConvert(const std::vector<std::string>& argv) {
    const Args args(argv, {"format"}, {"help"});
    if (args.flag("help")) {
        std::printf(
            "%s\n"
            "  CARMEN or rawlog IN to an MRPT rawlog OUT: observations-only (obs) or sensory\n"
            "  frames (sf); by default CARMEN becomes sf and a rawlog the other layout\n",
            kConvertUsage);
        return 0;
    }
    if (args.positional().size() != 2) throw ConfigError(kConvertUsage);
    const std::string& in = args.positional()[0];
    const std::string& out = args.positional()[1];
    std::error_code ec;
    if (std::filesystem::equivalent(in, out, ec))
        throw ConfigError("OUT must differ from IN (" + out + ")");
    const io::LogFormat input = io::detectLogFormat(in);
    const io::RawlogLayout layout = chooseLayout(args, input);
    auto source = io::openSource(in);
    std::size_t n = 0;
    try {
        io::RawlogWriter writer(out, layout);
        while (auto step = source->next()) {
            writer.write(*step);
            ++n;
        }
        writer.close();
    } catch (...) {
        // A half-written output would look like a valid, shorter log.
        std::filesystem::remove(out, ec);
        throw;
    }
    std::printf("converted %zu scans: %s (%s) -> %s (%s)\n", n, in.c_str(),
                io::toString(input).c_str(), out.c_str(),
                layout == io::RawlogLayout::Observations ? "rawlog-obs" : "rawlog-sf");
    return 0;
}

}  // namespace rbpf::cli
