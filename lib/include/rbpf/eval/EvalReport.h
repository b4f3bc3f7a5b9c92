#pragma once

#include <rbpf/eval/Ate.h>
#include <rbpf/eval/RelativeError.h>

#include <string>
#include <vector>

namespace rbpf::eval {

/// Everything `rbpf eval` reports: the ATE and one relative-error result per relations file.
struct EvalReport {
    std::string estimate_file;
    std::string reference_file;
    AteResult ate;
    struct Relations {
        std::string file;
        RelativeErrorResult error;
    };
    std::vector<Relations> relations;
};

/// Reads the files and computes the report (timestamps matched within `tolerance` seconds).
/// Throws IoError naming the file and line for unreadable or malformed input.
EvalReport evaluateFiles(const std::string& estimate_file, const std::string& reference_file,
                         const std::vector<std::string>& relations_files, double tolerance = 1e-3);

/// One JSON object: {"estimate", "reference", "ate": {rmse, mean, median, max, matched,
/// unmatched}, "relations": [{file, translation: {mean, std}, rotation_deg: {mean, std}, count,
/// unmatched}]}; NaN statistics are null. Ends with a newline.
std::string toJson(const EvalReport& report);

/// A human-readable table of the same numbers. Ends with a newline.
std::string toText(const EvalReport& report);

}  // namespace rbpf::eval
