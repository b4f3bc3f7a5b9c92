#include "Args.h"
#include "Commands.h"

#include <rbpf/core/Errors.h>
#include <rbpf/io/LogSummary.h>

#include <cstdio>

namespace rbpf::cli {

namespace {

constexpr const char* kInfoUsage = "usage: rbpf info INPUT [--json]";

}  // namespace

int runInfo(const std::vector<std::string>& argv) {
    const Args args(argv, {}, {"json", "help"});
    if (args.flag("help")) {
        std::printf(
            "%s\n"
            "  what a log (MRPT rawlog or CARMEN) holds: scan and odometry counts, duration,\n"
            "  sensors, rates, timestamps, beam layout\n",
            kInfoUsage);
        return 0;
    }
    if (args.positional().size() != 1) throw ConfigError(kInfoUsage);
    const io::LogSummary summary = io::summarizeLog(args.positional()[0]);
    const std::string text = args.flag("json") ? io::formatJson(summary) : io::formatText(summary);
    std::fputs(text.c_str(), stdout);
    return 0;
}

}  // namespace rbpf::cli
