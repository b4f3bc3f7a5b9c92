#include <rbpf/eval/EvalReport.h>
#include <rbpf/eval/TrajectoryIO.h>
#include <rbpf/export/JsonWriter.h>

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
    exporter::JsonWriter w(2);
    const auto count = [](std::size_t n) { return static_cast<std::uint64_t>(n); };
    w.beginObject();
    w.key("estimate").value(report.estimate_file);
    w.key("reference").value(report.reference_file);
    w.key("ate").beginObject();
    w.key("rmse").value(report.ate.rmse);
    w.key("mean").value(report.ate.mean);
    w.key("median").value(report.ate.median);
    w.key("max").value(report.ate.max);
    w.key("matched").value(count(report.ate.matched));
    w.key("unmatched").value(count(report.ate.unmatched));
    w.key("pairing").value(report.ate.pairing() == Pairing::Order ? "order" : "time");
    w.key("reference_repeats").value(count(report.ate.reference_repeats));
    w.endObject();
    w.key("relations").beginArray();
    for (const auto& rel : report.relations) {
        w.beginObject();
        w.key("file").value(rel.file);
        w.key("translation").beginObject();
        w.key("mean").value(rel.error.translation_mean);
        w.key("std").value(rel.error.translation_std);
        w.endObject();
        w.key("rotation_deg").beginObject();
        w.key("mean").value(rel.error.rotation_mean_deg);
        w.key("std").value(rel.error.rotation_std_deg);
        w.endObject();
        w.key("count").value(count(rel.error.count));
        w.key("unmatched").value(count(rel.error.unmatched));
        w.key("ambiguous").value(count(rel.error.ambiguous));
        w.endObject();
    }
    w.endArray();
    if (const auto& mn = report.motion_noise) {
        w.key("motion_noise").beginObject();
        w.key("srr").value(mn->motion.srr);
        w.key("srt").value(mn->motion.srt);
        w.key("str").value(mn->motion.str);
        w.key("stt").value(mn->motion.stt);
        w.key("sigma0").value(mn->motion.sigma0);
        w.key("sigma0_theta").value(mn->motion.sigma0_theta);
        w.key("linear_update").value(mn->linear_update);
        w.key("angular_update").value(mn->angular_update);
        w.key("increments").value(count(mn->fit.increments));
        w.key("unmatched").value(count(mn->fit.unmatched));
        w.key("rms_ratio").beginObject();
        w.key("x").value(mn->fit.x);
        w.key("y").value(mn->fit.y);
        w.key("theta").value(mn->fit.theta);
        w.key("all").value(mn->fit.all);
        w.endObject();
        w.endObject();
    }
    w.endObject();
    return w.str() + "\n";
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
