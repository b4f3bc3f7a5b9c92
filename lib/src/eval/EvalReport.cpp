#include <rbpf/eval/EvalReport.h>
#include <rbpf/eval/TrajectoryIO.h>

#include <nlohmann/json.hpp>

#include <cstdint>
#include <cstdio>

namespace rbpf::eval {

EvalReport evaluateFiles(const std::string& estimate_file, const std::string& reference_file,
                         const std::vector<std::string>& relations_files, double tolerance,
                         std::optional<EvalReport::MotionNoise> motion_noise) {
    EvalReport report;
    report.estimate_file = estimate_file;
    report.reference_file = reference_file;
    const std::vector<TimedPose> estimate = readTrajectory(estimate_file);
    const std::vector<TimedPose> reference = readTrajectory(reference_file);
    report.ate = computeAte(estimate, reference, tolerance);
    for (const std::string& file : relations_files)
        report.relations.push_back(
            {file, computeRelativeError(estimate, readRelations(file), tolerance)});
    if (motion_noise) {
        motion_noise->fit =
            fitMotionNoise(estimate, reference, motion_noise->motion, motion_noise->linear_update,
                           motion_noise->angular_update, tolerance);
        report.motion_noise = motion_noise;
    }
    return report;
}

std::string toJson(const EvalReport& report) {
    using Json = nlohmann::ordered_json;
    Json j;
    j["estimate"] = report.estimate_file;
    j["reference"] = report.reference_file;
    const AteResult& ate = report.ate;
    j["ate"] = {{"rmse", ate.rmse},
                {"mean", ate.mean},
                {"median", ate.median},
                {"max", ate.max},
                {"matched", ate.matched},
                {"unmatched", ate.unmatched},
                {"pairing", ate.pairing() == Pairing::Order ? "order" : "time"},
                {"reference_repeats", ate.reference_repeats}};
    Json& relations = j["relations"] = Json::array();
    for (const auto& rel : report.relations)
        relations.push_back(
            {{"file", rel.file},
             {"translation",
              {{"mean", rel.error.translation_mean}, {"std", rel.error.translation_std}}},
             {"rotation_deg",
              {{"mean", rel.error.rotation_mean_deg}, {"std", rel.error.rotation_std_deg}}},
             {"count", rel.error.count},
             {"unmatched", rel.error.unmatched},
             {"ambiguous", rel.error.ambiguous}});
    if (const auto& mn = report.motion_noise)
        j["motion_noise"] = {
            {"srr", mn->motion.srr},
            {"srt", mn->motion.srt},
            {"str", mn->motion.str},
            {"stt", mn->motion.stt},
            {"sigma0", mn->motion.sigma0},
            {"sigma0_theta", mn->motion.sigma0_theta},
            {"linear_update", mn->linear_update},
            {"angular_update", mn->angular_update},
            {"increments", mn->fit.increments},
            {"unmatched", mn->fit.unmatched},
            {"rms_ratio",
             {{"x", mn->fit.x}, {"y", mn->fit.y}, {"theta", mn->fit.theta}, {"all", mn->fit.all}}}};
    return j.dump(2) + "\n";
}

namespace {

std::string relationsText(const EvalReport& report) {
    std::string out;
    char line[512];
    out += "\nrelative error (Kummerle 2009)\n";
    std::snprintf(line, sizeof line, "%12s %12s %12s %12s %8s %9s %9s  %s\n", "trans mean m",
                  "trans std m", "rot mean deg", "rot std deg", "count", "unmatched", "ambiguous",
                  "relations");
    out += line;
    for (const auto& rel : report.relations) {
        std::snprintf(line, sizeof line, "%12.6f %12.6f %12.6f %12.6f %8zu %9zu %9zu  ",
                      rel.error.translation_mean, rel.error.translation_std,
                      rel.error.rotation_mean_deg, rel.error.rotation_std_deg, rel.error.count,
                      rel.error.unmatched, rel.error.ambiguous);
        out += line + rel.file + "\n";
    }
    return out;
}

std::string motionNoiseText(const EvalReport::MotionNoise& mn) {
    char line[512];
    std::snprintf(
        line, sizeof line,
        "\nmotion noise: the estimate's increments as odometry, one per update (after %g m "
        "travelled or %g rad turned), against E1 with srr %g, srt %g, str %g, stt %g, sigma0 "
        "%g m, sigma0_theta %g rad\n",
        mn.linear_update, mn.angular_update, mn.motion.srr, mn.motion.srt, mn.motion.str,
        mn.motion.stt, mn.motion.sigma0, mn.motion.sigma0_theta);
    std::string out = line;
    std::snprintf(line, sizeof line,
                  "  RMS error / sigma  x %.3f  y %.3f  theta %.3f  all %.3f  increments %zu  "
                  "unmatched %zu\n",
                  mn.fit.x, mn.fit.y, mn.fit.theta, mn.fit.all, mn.fit.increments,
                  mn.fit.unmatched);
    out += line;
    out += "  (1: E1 is as wide as the error; E1 fits best with every sigma times 'all')\n";
    return out;
}

}  // namespace

std::string toText(const EvalReport& report) {
    std::string out;
    char line[512];
    out += "estimate:  " + report.estimate_file + "\nreference: " + report.reference_file + "\n\n";
    std::snprintf(line, sizeof line,
                  "ATE (m, after SE(2) alignment)  rmse %.6f  mean %.6f  median %.6f  max %.6f"
                  "  matched %zu  unmatched %zu\n",
                  report.ate.rmse, report.ate.mean, report.ate.median, report.ate.max,
                  report.ate.matched, report.ate.unmatched);
    out += line;
    if (report.ate.pairing() == Pairing::Order) {
        std::snprintf(line, sizeof line,
                      "  paired by scan order: %zu reference poses share their timestamp with "
                      "another, so time cannot pair them\n",
                      report.ate.reference_repeats);
        out += line;
    }
    if (!report.relations.empty()) out += relationsText(report);
    if (report.motion_noise) out += motionNoiseText(*report.motion_noise);
    return out;
}

}  // namespace rbpf::eval
