#include "TempDir.h"

#include <rbpf/core/Errors.h>
#include <rbpf/eval/EvalReport.h>

#include <gtest/gtest.h>

#include <cmath>

using rbpf::eval::EvalReport;
using rbpf::eval::evaluateFiles;
using rbpf::test::TempDir;

TEST(EvalReport, JsonHasTheAgreedShape) {
    EvalReport report;
    report.estimate_file = "est.txt";
    report.reference_file = "ref.txt";
    report.ate.rmse = 0.5;
    report.ate.mean = 0.25;
    report.ate.median = 0.125;
    report.ate.max = 1.0;
    report.ate.matched = 7;
    report.ate.unmatched = 1;
    report.ate.reference_repeats = 6;
    EvalReport::Relations rel;
    rel.file = "a.relations";
    rel.error.translation_mean = 0.1;
    rel.error.translation_std = 0.2;
    rel.error.rotation_mean_deg = std::nan("");
    rel.error.rotation_std_deg = 4.0;
    rel.error.count = 3;
    rel.error.unmatched = 2;
    rel.error.ambiguous = 5;
    report.relations.push_back(rel);
    EXPECT_EQ(rbpf::eval::toJson(report),
              "{\n"
              "  \"estimate\": \"est.txt\",\n"
              "  \"reference\": \"ref.txt\",\n"
              "  \"ate\": {\n"
              "    \"rmse\": 0.5,\n"
              "    \"mean\": 0.25,\n"
              "    \"median\": 0.125,\n"
              "    \"max\": 1.0,\n"
              "    \"matched\": 7,\n"
              "    \"unmatched\": 1,\n"
              "    \"pairing\": \"order\",\n"
              "    \"reference_repeats\": 6\n"
              "  },\n"
              "  \"relations\": [\n"
              "    {\n"
              "      \"file\": \"a.relations\",\n"
              "      \"translation\": {\n"
              "        \"mean\": 0.1,\n"
              "        \"std\": 0.2\n"
              "      },\n"
              "      \"rotation_deg\": {\n"
              "        \"mean\": null,\n"
              "        \"std\": 4.0\n"
              "      },\n"
              "      \"count\": 3,\n"
              "      \"unmatched\": 2,\n"
              "      \"ambiguous\": 5\n"
              "    }\n"
              "  ]\n"
              "}\n");
}

TEST(EvalReport, EvaluatesFilesAndFormatsText) {
    TempDir dir;
    const std::string ref = dir.write("ref.txt", "1 0 0 0\n2 1 0 0\n3 2 0 0\n");
    const std::string est = dir.write("est.txt", "1 5 5 1\n2 5.5403023 5.8414710 1\n9 0 0 0\n");
    const std::string rel = dir.write("r.relations", "1 2 1 0 0 0 0 0\n2 3 1 0 0 0 0 0\n");
    const EvalReport r = evaluateFiles(est, ref, {rel});
    EXPECT_EQ(r.ate.matched, 2u);
    EXPECT_EQ(r.ate.unmatched, 1u);
    EXPECT_NEAR(r.ate.rmse, 0.0, 1e-6);
    ASSERT_EQ(r.relations.size(), 1u);
    EXPECT_EQ(r.relations[0].error.count, 1u);
    EXPECT_EQ(r.relations[0].error.unmatched, 1u);
    EXPECT_NEAR(r.relations[0].error.translation_mean, 0.0, 1e-6);

    const std::string text = rbpf::eval::toText(r);
    EXPECT_NE(text.find("rmse 0.000000"), std::string::npos) << text;
    EXPECT_NE(text.find("matched 2  unmatched 1"), std::string::npos) << text;
    EXPECT_NE(text.find(rel), std::string::npos) << text;
}

TEST(EvalReport, BadRelationsFileIsAnIoErrorNamingIt) {
    TempDir dir;
    const std::string ref = dir.write("ref.txt", "1 0 0 0\n");
    const std::string rel = dir.write("bad.relations", "1 2 1 0\n");
    try {
        evaluateFiles(ref, ref, {rel});
        FAIL() << "no IoError";
    } catch (const rbpf::IoError& e) {
        EXPECT_NE(std::string(e.what()).find(rel + ":1:"), std::string::npos) << e.what();
    }
}
