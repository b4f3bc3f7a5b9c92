#pragma once

#include <rbpf/eval/Ate.h>
#include <rbpf/eval/MotionNoise.h>
#include <rbpf/eval/RelativeError.h>

#include <optional>
#include <string>
#include <vector>

namespace rbpf::eval {

/// Everything `rbpf eval` reports: the ATE, one relative-error result per relations file and,
/// when asked, the estimate's increments scored as odometry against a motion model.
struct EvalReport {
    std::string estimate_file;
    std::string reference_file;
    AteResult ate;
    struct Relations {
        std::string file;
        RelativeErrorResult error;
    };
    std::vector<Relations> relations;
    struct MotionNoise {
        filter::MotionParams motion;
        double linear_update = 0.0;   ///< m
        double angular_update = 0.0;  ///< rad
        MotionNoiseFit fit;
    };
    std::optional<MotionNoise> motion_noise;  ///< `rbpf eval --motion-noise`
};

/// Reads the files and computes the report (timestamps matched within `tolerance` seconds);
/// with `motion_noise` (its model and update thresholds), also its fit (fitMotionNoise).
/// Throws IoError naming the file and line for unreadable or malformed input.
EvalReport evaluateFiles(const std::string& estimate_file, const std::string& reference_file,
                         const std::vector<std::string>& relations_files, double tolerance = 1e-3,
                         std::optional<EvalReport::MotionNoise> motion_noise = std::nullopt);

/// One JSON object: {"estimate", "reference", "ate": {rmse, mean, median, max, matched,
/// unmatched}, "relations": [{file, translation: {mean, std}, rotation_deg: {mean, std}, count,
/// unmatched}]}, with --motion-noise also "motion_noise": {srr, srt, str, stt, sigma0,
/// sigma0_theta, linear_update, angular_update, increments, unmatched, rms_ratio: {x, y, theta,
/// all}}; NaN statistics are null. Ends with a newline.
std::string toJson(const EvalReport& report);

/// A human-readable table of the same numbers. Ends with a newline.
std::string toText(const EvalReport& report);

}  // namespace rbpf::eval
