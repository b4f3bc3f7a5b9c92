#include <rbpf/eval/EvalReport.h>
#include <rbpf/eval/TrajectoryIO.h>
#include <rbpf/export/JsonWriter.h>

#include <cstdint>
#include <cstdio>

namespace rbpf::eval {

EvalReport evaluateFiles(const std::string& estimate_file, const std::string& reference_file,
                         const std::vector<std::string>& relations_files, double tolerance) {
    EvalReport report;
    report.estimate_file = estimate_file;
    report.reference_file = reference_file;
    const std::vector<TimedPose> estimate = readTrajectory(estimate_file);
    const std::vector<TimedPose> reference = readTrajectory(reference_file);
    report.ate = computeAte(estimate, reference, tolerance);
    for (const std::string& file : relations_files)
        report.relations.push_back(
            {file, computeRelativeError(estimate, readRelations(file), tolerance)});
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
    w.endObject();
    return w.str() + "\n";
}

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
    if (report.relations.empty()) return out;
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

}  // namespace rbpf::eval
