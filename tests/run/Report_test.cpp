// report.json carries what a filter reports by name: each step's diagnostics, and their totals by
// kind (Counts and Events summed, Means averaged over the steps that report them), with no name
// known to the core.
#include <rbpf/run/Report.h>

#include <gtest/gtest.h>

using namespace rbpf;
using Kind = filter::Diagnostic::Kind;

namespace {

bool has(const std::string& text, const std::string& part) {
    return text.find(part) != std::string::npos;
}

}  // namespace

TEST(Report, DiagnosticsAreWrittenPerStepAndTotalledByKind) {
    run::RunRecord record;
    for (int i = 0; i < 3; ++i) {
        filter::StepStats s;
        s.index = static_cast<std::size_t>(i);
        s.timestamp = i;
        if (i < 2) s.count("children", i + 1.0);       // 1, 2, -
        s.set("spread", 0.5 + i, Kind::Mean);          // 0.5, 1.5, 2.5
        if (i == 1) s.set("round", 1.0, Kind::Event);  // on step 1 only
        record.steps.push_back(s);
        record.online.push_back({static_cast<double>(i), {}});
        record.odometry.push_back({static_cast<double>(i), {}});
    }
    const run::MapConfig config;
    const ParamSet params;
    run::ReportInputs in;
    in.input = "x.clf";
    in.config = &config;
    in.params = &params;
    in.record = &record;
    const std::string json = run::buildReportJson(in);
    const std::size_t totals = json.find("\"totals\"");
    const std::size_t steps = json.find("\"steps\": [");
    ASSERT_NE(totals, std::string::npos);
    ASSERT_NE(steps, std::string::npos);
    const std::string head = json.substr(totals, steps - totals);
    EXPECT_TRUE(has(head, "\"children\": 3")) << head;
    EXPECT_TRUE(has(head, "\"spread\": 1.5")) << head;
    EXPECT_TRUE(has(head, "\"round\": 1")) << head;
    const std::string body = json.substr(steps);
    EXPECT_TRUE(has(body, "\"spread\": 2.5")) << body;
    EXPECT_TRUE(has(body, "\"children\": 2")) << body;
}

TEST(Report, AFilterThatReportsNothingByNameHasNoStepDiagnostics) {
    run::RunRecord record;
    filter::StepStats s;
    record.steps.push_back(s);
    record.online.push_back({0.0, {}});
    record.odometry.push_back({0.0, {}});
    const run::MapConfig config;
    const ParamSet params;
    run::ReportInputs in;
    in.config = &config;
    in.params = &params;
    in.record = &record;
    const std::string json = run::buildReportJson(in);
    const std::size_t steps = json.find("\"steps\": [");
    ASSERT_NE(steps, std::string::npos);
    EXPECT_FALSE(has(json.substr(steps), "diagnostics")) << json;
}
