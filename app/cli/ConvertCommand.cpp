#include "Args.h"
#include "Commands.h"

#include <rbpf/core/Errors.h>
#include <rbpf/core/NumberText.h>
#include <rbpf/eval/TimeIndex.h>
#include <rbpf/eval/TrajectoryIO.h>
#include <rbpf/io/LogFormat.h>
#include <rbpf/io/Source.h>
#include <rbpf/mrpt/RawlogWriter.h>

#include <filesystem>
#include <optional>
#include <string>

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

constexpr const char* kConvertUsage =
    "usage: rbpf convert IN OUT [--format obs|sf] [--odometry-from REF.txt [--tolerance S]]";

/// Replaces each step's odometry with its scan's pose in a reference trajectory.
class OdometryFromReference {
   public:
    OdometryFromReference(std::string path, double tolerance)
        : path_(std::move(path)),
          poses_(eval::readTrajectory(path_)),
          pairing_(poses_, tolerance),
          tolerance_(tolerance) {}
    // pairing_ refers to poses_.
    OdometryFromReference(const OdometryFromReference&) = delete;
    OdometryFromReference& operator=(const OdometryFromReference&) = delete;

    void apply(io::Step& step) const {
        const auto i = pairing_.find(step.index, step.timestamp);
        if (!i)
            throw IoError(path_ + ": no pose for scan " + std::to_string(step.index + 1) +
                          " (t = " + formatNumber(step.timestamp) + " s) within " +
                          formatNumber(tolerance_) + " s" +
                          (pairing_.pairing() == eval::Pairing::Order
                               ? " at the same position (its times repeat, so poses pair by "
                                 "scan order)"
                               : ""));
        step.odometry = poses_[*i].pose;
        step.has_odometry = true;
    }

   private:
    std::string path_;
    std::vector<TimedPose> poses_;
    eval::ReferencePairing pairing_;
    double tolerance_;
};

}  // namespace

int runConvert(const std::vector<std::string>& argv) {
    const Args args(argv, {"format", "odometry-from", "tolerance"}, {"help"});
    if (args.flag("help")) {
        std::printf(
            "%s\n"
            "  CARMEN or rawlog IN to an MRPT rawlog OUT: observations-only (obs) or sensory\n"
            "  frames (sf); by default CARMEN becomes sf and a rawlog the other layout\n"
            "  --odometry-from REF.txt: each scan's odometry is its pose in REF (`t x y theta`\n"
            "    lines, as rbpf map's trajectory.txt or a dataset's .ref.txt), paired by time\n"
            "    within S seconds (default 0.001), or by scan order when REF repeats times;\n"
            "    exact odometry, to see what a filter makes of the scans alone\n",
            kConvertUsage);
        return 0;
    }
    if (args.positional().size() != 2) throw ConfigError(kConvertUsage);
    const double tolerance = args.real("tolerance").value_or(1e-3);
    if (!(tolerance >= 0.0)) throw ConfigError("option --tolerance: must be >= 0 seconds");
    if (args.value("tolerance") && !args.value("odometry-from"))
        throw ConfigError("option --tolerance: only with --odometry-from");
    const std::string& in = args.positional()[0];
    const std::string& out = args.positional()[1];
    std::error_code ec;
    if (std::filesystem::equivalent(in, out, ec))
        throw ConfigError("OUT must differ from IN (" + out + ")");
    const io::LogFormat input = io::detectLogFormat(in);
    const io::RawlogLayout layout = chooseLayout(args, input);
    std::optional<OdometryFromReference> reference;
    if (const auto ref = args.value("odometry-from")) reference.emplace(*ref, tolerance);
    auto source = io::openSource(in);
    std::size_t n = 0;
    try {
        io::RawlogWriter writer(out, layout);
        while (auto step = source->next()) {
            if (reference) reference->apply(*step);
            writer.write(*step);
            ++n;
        }
        writer.close();
    } catch (...) {
        // A half-written output would look like a valid, shorter log.
        std::filesystem::remove(out, ec);
        throw;
    }
    std::printf(
        "converted %zu scans: %s (%s) -> %s (%s)%s%s\n", n, in.c_str(), io::toString(input).c_str(),
        out.c_str(), layout == io::RawlogLayout::Observations ? "rawlog-obs" : "rawlog-sf",
        reference ? ", odometry from " : "", reference ? args.value("odometry-from")->c_str() : "");
    return 0;
}

}  // namespace rbpf::cli
