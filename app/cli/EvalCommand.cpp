#include "Args.h"
#include "Commands.h"

#include <rbpf/core/Errors.h>
#include <rbpf/core/NumberText.h>
#include <rbpf/core/Params.h>
#include <rbpf/eval/EvalReport.h>
#include <rbpf/filter/RbpfParams.h>

#include <algorithm>
#include <array>
#include <cstdio>

namespace rbpf::cli {

namespace {

constexpr const char* kEvalUsage =
    "usage: rbpf eval --estimate T.txt --reference R.txt [--relations REL]... [--tolerance S] "
    "[--motion-noise [--set key=value]...] [--json]";
constexpr const char* kEvalHelp =
    "  ATE (RMSE after the best SE(2) alignment) of T.txt against R.txt, poses paired by time\n"
    "  within S seconds (default 0.001), or by scan order when the reference repeats times;\n"
    "  with --relations, the Kummerle 2009 relative error over each relation file;\n"
    "  with --motion-noise, T.txt's increments between updates (a log's odometry.txt from\n"
    "  `rbpf map`) scored as odometry: the RMS of their error against the reference's over\n"
    "  the motion model's sigmas (E1), per axis and overall, for the filter defaults or\n"
    "  --set srr, srt, str, stt, sigma0, sigma0_theta, linear_update, angular_update\n";

/// The motion model and update thresholds of `rbpf map`'s defaults, with `--set` applied.
eval::EvalReport::MotionNoise motionNoiseSettings(const std::vector<std::string>& sets) {
    static const std::array<const char*, 8> kKeys = {
        "srr", "srt", "str", "stt", "sigma0", "sigma0_theta", "linear_update", "angular_update"};
    ParamSet params(filter::rbpfCommonParams());
    for (const std::string& kv : sets) {
        const std::pair<std::string, std::string> set = splitAssignment(kv);
        const std::string& key = set.first;
        if (std::find_if(kKeys.begin(), kKeys.end(), [&](const char* k) { return key == k; }) ==
            kKeys.end())
            throw ConfigError("--set " + key +
                              ": not a motion-model key (srr, srt, str, stt, sigma0, "
                              "sigma0_theta, linear_update, angular_update)");
        params.setFromText(key, set.second, "--set " + key);
    }
    const filter::RbpfParams p = filter::fromParamSet(params);
    eval::EvalReport::MotionNoise mn;
    mn.motion = p.motion;
    mn.linear_update = p.linear_update;
    mn.angular_update = p.angular_update;
    return mn;
}

}  // namespace

int runEval(const std::vector<std::string>& argv) {
    const Args args(argv, {"estimate", "reference", "relations", "tolerance", "set"},
                    {"json", "help", "motion-noise"});
    if (args.flag("help")) {
        std::printf("%s\n%s", kEvalUsage, kEvalHelp);
        return 0;
    }
    if (!args.positional().empty())
        throw ConfigError("unexpected argument '" + args.positional().front() + "' (" + kEvalUsage +
                          ")");
    const auto estimate = args.value("estimate");
    if (!estimate) throw ConfigError("missing option --estimate T.txt");
    const auto reference = args.value("reference");
    if (!reference) throw ConfigError("missing option --reference R.txt");
    const double tolerance = args.real("tolerance").value_or(1e-3);
    if (!(tolerance >= 0.0)) throw ConfigError("option --tolerance: must be >= 0 seconds");

    std::optional<eval::EvalReport::MotionNoise> motion_noise;
    if (args.flag("motion-noise"))
        motion_noise = motionNoiseSettings(args.values("set"));
    else if (!args.values("set").empty())
        throw ConfigError("option --set: only with --motion-noise");

    const eval::EvalReport report = eval::evaluateFiles(
        *estimate, *reference, args.values("relations"), tolerance, motion_noise);
    // Nothing in common usually means the wrong pair of files (or a time offset): say so.
    if (report.ate.matched == 0)
        throw IoError::at(*estimate, 0,
                          "no pose has a reference pose in " + *reference + " within " +
                              std::to_string(tolerance) + " s (see --tolerance)");
    // Relations name poses by time; when the estimate stamps many poses alike, none can be
    // placed (a log that stamps every scan alike): say so rather than print an empty row.
    for (const auto& rel : report.relations)
        if (rel.error.count == 0 && rel.error.ambiguous > 0)
            throw IoError::at(rel.file, 0,
                              std::to_string(rel.error.ambiguous) +
                                  " relations name a timestamp that several poses of " + *estimate +
                                  " share, so none can be scored (the ATE, without "
                                  "--relations, pairs such logs by scan order)");
    if (report.motion_noise && report.motion_noise->fit.increments == 0)
        throw IoError::at(*estimate, 0,
                          "no odometry increment to score: no two poses paired with " + *reference +
                              " are an update apart (" +
                              formatNumber(report.motion_noise->linear_update) + " m or " +
                              formatNumber(report.motion_noise->angular_update) + " rad)");
    const std::string text = args.flag("json") ? eval::toJson(report) : eval::toText(report);
    std::fputs(text.c_str(), stdout);
    return 0;
}

}  // namespace rbpf::cli
