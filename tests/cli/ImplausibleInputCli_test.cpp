// Issue 25: one bad line of a log is named and handled (io::InputGuard), and maps stay within
// max_map_extent, instead of std::bad_alloc or tens of GB. Each log is the first 400 lines of
// aces with one line changed. The commands run under a 4 GB address-space limit, so a regression
// fails with an allocation error rather than taking the machine.
#include "Datasets.h"
#include "ReadFile.h"
#include "RunCommand.h"
#include "TempDir.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

using rbpf::test::rbpfExe;
using rbpf::test::runCommand;
using rbpf::test::shellQuote;
using rbpf::test::TempDir;

namespace {

const std::string kAces = rbpf::test::radish("aces.clf.gz");

const TempDir& scratch() {
    static const TempDir dir;
    return dir;
}

/// The first 400 lines of aces, one per element.
const std::vector<std::string>& acesHead() {
    static const std::vector<std::string> lines = [] {
        const auto r = runCommand("zcat " + shellQuote(kAces) + " | head -n 400");
        std::vector<std::string> out;
        std::istringstream in(r.output);
        for (std::string line; std::getline(in, line);) out.push_back(line);
        return out;
    }();
    return lines;
}

/// 1-based line number of the n-th (1-based) line starting with `type`.
std::size_t nthLine(const std::string& type, int n) {
    const auto& lines = acesHead();
    for (std::size_t i = 0; i < lines.size(); ++i)
        if (lines[i].compare(0, type.size() + 1, type + " ") == 0 && --n == 0) return i + 1;
    ADD_FAILURE() << "no such line";
    return 0;
}

/// The fields of a line.
std::vector<std::string> fields(const std::string& line) {
    std::istringstream in(line);
    std::vector<std::string> f;
    for (std::string t; in >> t;) f.push_back(t);
    return f;
}

std::string join(const std::vector<std::string>& f) {
    std::string s;
    for (const auto& t : f) s += (s.empty() ? "" : " ") + t;
    return s;
}

/// Writes aces' first 400 lines with line `line_no` (1-based) replaced; returns the path.
std::string logWith(const std::string& name, std::size_t line_no, const std::string& line) {
    std::string text;
    const auto& lines = acesHead();
    for (std::size_t i = 0; i < lines.size(); ++i)
        text += (i + 1 == line_no ? line : lines[i]) + "\n";
    return scratch().write(name, text);
}

/// Line `line_no` with field `index` set to `value`.
std::string withField(std::size_t line_no, std::size_t index, const std::string& value) {
    auto f = fields(acesHead()[line_no - 1]);
    f.at(index) = value;
    return join(f);
}

std::string outDir(const std::string& name) { return scratch().file(name); }

// A 4 GB address-space limit turns an unbounded allocation into a quick failure. Not under
// AddressSanitizer, which reserves terabytes of address space at start; the peak RSS each test
// checks bounds the run there.
#ifdef __SANITIZE_ADDRESS__
constexpr char kAddressLimit[] = "";
#else
constexpr char kAddressLimit[] = "ulimit -v 4000000; ";
#endif

rbpf::test::CommandResult map(const std::string& log, const std::string& out,
                              const std::string& extra = "") {
    return runCommand(kAddressLimit + rbpfExe() + " map " + shellQuote(log) +
                      " --quiet --filter basic --particles 2 --seed 1 --out " + shellQuote(out) +
                      " " + extra);
}

long long peakRss(const std::string& out) {
    const std::string report = rbpf::test::readFile(out + "/report.json");
    std::smatch m;
    if (!std::regex_search(report, m, std::regex("\"peak_rss_bytes\": *([0-9]+)"))) return -1;
    return std::stoll(m[1]);
}

/// The metres of the implausible odometry step reported as `where`: implausible odometry step:
/// <m> m ..., or 0 when there is no such message.
double stepSize(const std::string& output, const std::string& where) {
    const std::string key = where + ": implausible odometry step: ";
    const std::size_t at = output.find(key);
    return at == std::string::npos ? 0.0 : std::stod(output.substr(at + key.size()));
}

std::string odomGlitch(std::size_t line_no) { return withField(line_no, 1, "100000"); }

class OdometryGlitch : public ::testing::TestWithParam<int> {};

TEST_P(OdometryGlitch, IsNamedDroppedAndMapsInBoundedMemory) {
    const std::size_t line = nthLine("ODOM", GetParam());
    const std::string log = logWith("glitch.clf", line, odomGlitch(line));
    const std::string out = outDir("glitch-out");
    const auto r = map(log, out);
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_GT(stepSize(r.output, "rbpf map: warning: " + log + ":" + std::to_string(line)), 99e3)
        << r.output;
    const long long peak = peakRss(out);
    ASSERT_GT(peak, 0);
    EXPECT_LT(peak, 400ll << 20) << "peak resident bytes";  // the clean log needs ~160 MB
    // The odometry goes on from where it was: no pose of odometry.txt is km away.
    std::istringstream odo(rbpf::test::readFile(out + "/odometry.txt"));
    for (std::string l; std::getline(odo, l);) {
        if (l.empty() || l[0] == '#') continue;
        const auto f = fields(l);
        ASSERT_GE(f.size(), 3u);
        EXPECT_LT(std::abs(std::stod(f[1])), 100.0) << l;
    }
}

TEST_P(OdometryGlitch, StopsWithExit2UnderStrict) {
    const std::size_t line = nthLine("ODOM", GetParam());
    const std::string log = logWith("glitch-strict.clf", line, odomGlitch(line));
    const auto r = map(log, outDir("glitch-strict-out"), "--strict");
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_GT(stepSize(r.output, "rbpf map: " + log + ":" + std::to_string(line)), 99e3)
        << r.output;
}

// The 11th and the 41st ODOM lines, as in issue 25.
INSTANTIATE_TEST_SUITE_P(ImplausibleInputCli, OdometryGlitch, ::testing::Values(11, 41));

TEST(ImplausibleInputCli, MapBeyondMaxMapExtentStopsNamingTheStep) {
    const std::string log = logWith("extent.clf", 1, acesHead()[0]);
    const auto r = map(log, outDir("extent-out"), "--set max_map_extent=20");
    EXPECT_EQ(r.exit_code, 3) << r.output;
    EXPECT_TRUE(std::regex_search(
        r.output, std::regex(": step [0-9]+ \\(t = [0-9.]+ s\\): the map would span [0-9.]+ m x "
                             "[0-9.]+ m, beyond max_map_extent = 20 m")))
        << r.output;
    EXPECT_EQ(r.output.find("bad_alloc"), std::string::npos) << r.output;
}

/// Maps aces with field `index` of line `line` set to `value`: exit 2, "LOG:LINE: message".
// A record no policy can use, part-way through the log: the scans before it are mapped and
// written, the error is named, exit 5; with --strict it is the error it was (exit 2, nothing
// written).
void expectErrorAt(std::size_t line, std::size_t index, const std::string& value,
                   const std::string& message) {
    const std::string log = logWith("error.clf", line, withField(line, index, value));
    const std::string where = log + ":" + std::to_string(line) + ": " + message;
    const std::string out = outDir("error-out");
    const auto r = map(log, out);
    EXPECT_EQ(r.exit_code, 5) << r.output;
    EXPECT_NE(r.output.find(where), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("scans read before it are mapped"), std::string::npos) << r.output;
    EXPECT_TRUE(std::filesystem::exists(out + "/map.png"));
    EXPECT_NE(rbpf::test::readFile(out + "/report.json")
                  .find("\"stop_reason\": \"input ended early: " + where),
              std::string::npos);
    const std::string strict_out = outDir("error-strict-out");
    const auto strict = map(log, strict_out, "--strict");
    EXPECT_EQ(strict.exit_code, 2) << strict.output;
    EXPECT_NE(strict.output.find(where), std::string::npos) << strict.output;
    EXPECT_FALSE(std::filesystem::exists(strict_out + "/map.png"));
}

TEST(ImplausibleInputCli, NonFiniteScanTimestampIsAnErrorNamingTheLine) {
    const std::size_t line = nthLine("FLASER", 20);
    expectErrorAt(line, fields(acesHead()[line - 1]).size() - 3, "nan",
                  "scan timestamp is not finite");
}

TEST(ImplausibleInputCli, NonFiniteOdometryTimestampIsAnErrorNamingTheLine) {
    expectErrorAt(nthLine("ODOM", 20), 7, "inf", "ODOM: timestamp is not finite");
}

TEST(ImplausibleInputCli, TimestampJumpOfHoursIsAWarningOrUnderStrictAnError) {
    const std::size_t line = nthLine("FLASER", 20);
    const auto f = fields(acesHead()[line - 1]);
    const double t = std::stod(f[f.size() - 3]) + 7200.0;
    const std::string log =
        logWith("jump.clf", line, withField(line, f.size() - 3, std::to_string(t)));
    const std::string where = log + ":" + std::to_string(line) + ": scan timestamps jump by 7200";
    const auto r = map(log, outDir("jump-out"));
    EXPECT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find("rbpf map: warning: " + where), std::string::npos) << r.output;
    const auto strict = map(log, outDir("jump-strict-out"), "--strict");
    EXPECT_EQ(strict.exit_code, 2) << strict.output;
    EXPECT_NE(strict.output.find("rbpf map: " + where), std::string::npos) << strict.output;
}

TEST(ImplausibleInputCli, BeamCountChangeIsAWarningNamingTheLine) {
    const std::size_t line = nthLine("FLASER", 20);
    auto f = fields(acesHead()[line - 1]);
    f.erase(f.begin() + 2 + 90, f.begin() + 2 + 180);  // the last 90 beams
    f[1] = "90";
    const std::string log = logWith("beams.clf", line, join(f));
    const auto r = map(log, outDir("beams-out"));
    EXPECT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find("rbpf map: warning: " + log + ":" + std::to_string(line) +
                            ": scan of 90 beams; this sensor's first had 180"),
              std::string::npos)
        << r.output;
}

TEST(ImplausibleInputCli, RangesBeyondAnySensorsAreFlaggedInvalidWithAWarning) {
    // The sensor claims a range of 1e30 m, and one beam reads 1e20 m.
    const std::size_t line = nthLine("FLASER", 20);
    std::string text;
    const auto& lines = acesHead();
    for (std::size_t i = 0; i < lines.size(); ++i) {
        if (i == 1) text += "PARAM robot_front_laser_max 1e30 nohost 0\n";
        text += (i + 1 == line ? withField(line, 50, "1e20") : lines[i]) + "\n";
    }
    const std::string log = scratch().write("range.clf", text);
    const std::string out = outDir("range-out");
    // max_usable_range=0: beams count up to the sensor's range, which would be 1e30 m.
    const auto r = map(log, out, "--set max_usable_range=0");
    EXPECT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(
        r.output.find("rbpf map: warning: " + log + ":" + std::to_string(nthLine("FLASER", 1) + 1) +
                      ": sensor range 1e+30 m is beyond any sensor's (limit 1000 m): taken "
                      "as 1000 m"),
        std::string::npos)
        << r.output;
    EXPECT_NE(r.output.find("rbpf map: warning: " + log + ":" + std::to_string(line + 1) +
                            ": 1 beams beyond 1000 m (up to 1e+20 m): flagged invalid"),
              std::string::npos)
        << r.output;
    EXPECT_LT(peakRss(out), 1ll << 30);  // 1000 m rays; the clean log needs ~160 MB
}

/// FLASER line `line_no` with every range replaced by `value`, or only every other one.
std::string withRanges(std::size_t line_no, const std::string& value, bool every_other = false) {
    auto f = fields(acesHead()[line_no - 1]);
    const int n = std::stoi(f.at(1));
    for (int k = 0; k < n; ++k)
        if (!every_other || k % 2 == 0) f.at(2 + static_cast<std::size_t>(k)) = value;
    return join(f);
}

TEST(ImplausibleInputCli, AScanOfNaNRangesOnlyIsAWarningNamingTheLine) {
    const std::size_t line = nthLine("FLASER", 20);
    const std::string log = logWith("nan-scan.clf", line, withRanges(line, "nan"));
    const std::string where = log + ":" + std::to_string(line) +
                              ": scan has no usable range (180 of 180 beams NaN or infinite)";
    const auto r = map(log, outDir("nan-scan-out"));
    EXPECT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find("rbpf map: warning: " + where + ": only its odometry is used"),
              std::string::npos)
        << r.output;
    const auto strict = map(log, outDir("nan-scan-strict-out"), "--strict");
    EXPECT_EQ(strict.exit_code, 2) << strict.output;
    EXPECT_NE(strict.output.find("rbpf map: " + where + " (strict)"), std::string::npos)
        << strict.output;
}

TEST(ImplausibleInputCli, NaNAmongUsableRangesIsQuiet) {
    // Some sensors write NaN for a beam without a return: the scan is used as it is.
    const std::size_t line = nthLine("FLASER", 20);
    const std::string log = logWith("nan-some.clf", line, withRanges(line, "nan", true));
    const auto r = map(log, outDir("nan-some-out"));
    EXPECT_EQ(r.exit_code, 0) << r.output;
    EXPECT_EQ(r.output.find("warning"), std::string::npos) << r.output;
}

TEST(ImplausibleInputCli, ALogWithNoUsableRangeIsExit2AfterItsOutputs) {
    std::string text;
    std::size_t scans = 0;
    const auto& lines = acesHead();
    for (std::size_t i = 0; i < lines.size(); ++i) {
        const bool scan = lines[i].compare(0, 7, "FLASER ") == 0;
        scans += scan ? 1 : 0;
        text += (scan ? withRanges(i + 1, "nan") : lines[i]) + "\n";
    }
    const std::string log = scratch().write("nan-all.clf", text);
    const std::string out = outDir("nan-all-out");
    const auto r = map(log, out);
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find("rbpf map: " + log + ": none of its " + std::to_string(scans) +
                            " scans has a usable range"),
              std::string::npos)
        << r.output;
    EXPECT_TRUE(std::filesystem::exists(out + "/report.json")) << r.output;
}

}  // namespace
