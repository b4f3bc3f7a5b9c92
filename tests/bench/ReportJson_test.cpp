// The bench reads report.json back by key paths: a missing key, null (a non-finite figure) or a
// string is NaN, a boolean 0 or 1; a file that is not JSON is an IoError naming it.
#include "ReportJson.h"
#include "TempDir.h"

#include <rbpf/core/Errors.h>

#include <gtest/gtest.h>

#include <cmath>

using namespace rbpf;

TEST(ReportJson, NumbersAtKeyPaths) {
    test::TempDir dir;
    const std::string path =
        dir.write("report.json",
                  R"({"totals": {"steps": 3, "diagnostics": {"ga_round": 2.0, "alpha_mean": null}},
            "steps": [{"resampled": true, "name": "x"}]})");
    const nlohmann::json j = bench::readReportJson(path);
    EXPECT_EQ(bench::numberAt(j, {"totals", "steps"}), 3.0);
    EXPECT_EQ(bench::numberAt(j, {"totals", "diagnostics", "ga_round"}), 2.0);
    EXPECT_TRUE(std::isnan(bench::numberAt(j, {"totals", "diagnostics", "alpha_mean"})));
    EXPECT_TRUE(std::isnan(bench::numberAt(j, {"totals", "no_such_key"})));
    EXPECT_TRUE(std::isnan(bench::numberAt(j, {"totals", "steps", "deeper"})));
    EXPECT_EQ(bench::numberAt(j["steps"][0], {"resampled"}), 1.0);
    EXPECT_TRUE(std::isnan(bench::numberAt(j["steps"][0], {"name"})));
}

TEST(ReportJson, AFileThatIsNotJsonIsNamed) {
    test::TempDir dir;
    const std::string path = dir.write("report.json", "{\"totals\": {\"steps\": 3,");
    try {
        bench::readReportJson(path);
        FAIL() << "a truncated report was read";
    } catch (const IoError& e) {
        EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    }
    EXPECT_THROW(bench::readReportJson(dir.file("missing.json")), IoError);
}
