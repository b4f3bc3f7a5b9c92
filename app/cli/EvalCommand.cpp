#include "Args.h"
#include "Commands.h"

#include <rbpf/core/Errors.h>
#include <rbpf/eval/EvalReport.h>

#include <cstdio>

namespace rbpf::cli {

namespace {

constexpr const char* kEvalUsage =
    "usage: rbpf eval --estimate T.txt --reference R.txt [--relations REL]... [--tolerance S] "
    "[--json]";
constexpr const char* kEvalHelp =
    "  ATE (RMSE after the best SE(2) alignment) of T.txt against R.txt, poses paired by time\n"
    "  within S seconds (default 0.001), or by scan order when the reference repeats times;\n"
    "  with --relations, the Kummerle 2009 relative error over each relation file\n";

}  // namespace

int runEval(const std::vector<std::string>& argv) {
    const Args args(argv, {"estimate", "reference", "relations", "tolerance"}, {"json", "help"});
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

    const eval::EvalReport report =
        eval::evaluateFiles(*estimate, *reference, args.values("relations"), tolerance);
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
    const std::string text = args.flag("json") ? eval::toJson(report) : eval::toText(report);
    std::fputs(text.c_str(), stdout);
    return 0;
}

}  // namespace rbpf::cli
