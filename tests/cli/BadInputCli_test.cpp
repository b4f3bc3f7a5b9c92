// Bad input and wrong arguments: a message naming the file, line or key, the documented exit
// code (1 usage/config, 2 input), never a crash.
#include <RunCommand.h>
#include <TempDir.h>
#include "Datasets.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

namespace fs = std::filesystem;
using rbpf::test::rbpfExe;
using rbpf::test::runCommand;
using rbpf::test::shellQuote;
using rbpf::test::TempDir;

namespace {

const std::string kAces = rbpf::test::radish("aces.clf.gz");

/// This test program's scratch folder, removed when it exits.
const TempDir& scratch() {
    static const TempDir dir;
    return dir;
}

fs::path tempFile(const std::string& name, const std::string& content) {
    return scratch().write(name, content);
}

std::string mapCommand(const std::string& input, const std::string& extra = "") {
    const fs::path out = scratch().dir() / "out";
    return rbpfExe() + " map " + shellQuote(input) + " --quiet --out " + shellQuote(out) + " " +
           extra;
}

TEST(BadInputCli, MissingFileNamesIt) {
    const auto r = runCommand(mapCommand("/nonexistent/run.clf"));
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find("/nonexistent/run.clf"), std::string::npos) << r.output;
}

TEST(BadInputCli, EmptyFile) {
    const auto p = tempFile("rbpf_empty.clf", "");
    const auto r = runCommand(mapCommand(p.string()));
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find(p.string()), std::string::npos) << r.output;
}

TEST(BadInputCli, RandomBytes) {
    std::string junk;
    for (int i = 0; i < 4096; ++i) junk += static_cast<char>((i * 2654435761u) >> 13);
    const auto p = tempFile("rbpf_random.rawlog", junk);
    const auto r = runCommand(mapCommand(p.string()));
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find(p.string()), std::string::npos) << r.output;
}

TEST(BadInputCli, CarmenLineWithTooFewFieldsNamesTheLine) {
    const auto p =
        tempFile("rbpf_short.clf", "# test\nODOM 0 0 0 0 0 0 1.0 host 1.0\nFLASER 3 1.0 2.0\n");
    const auto r = runCommand(mapCommand(p.string()));
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find(p.string() + ":3"), std::string::npos) << r.output;
}

TEST(BadInputCli, UnknownFilterIsAUsageError) {
    const auto r = runCommand(mapCommand(kAces, "--filter no-such-filter"));
    EXPECT_EQ(r.exit_code, 1) << r.output;
    EXPECT_NE(r.output.find("no-such-filter"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("basic"), std::string::npos) << "lists the known filters: " << r.output;
}

TEST(BadInputCli, UnknownParameterNamesTheKey) {
    const auto r = runCommand(mapCommand(kAces, "--set no_such_param=1"));
    EXPECT_EQ(r.exit_code, 1) << r.output;
    EXPECT_NE(r.output.find("filter.params.no_such_param"), std::string::npos) << r.output;
}

TEST(BadInputCli, OutOfRangeParameterNamesTheKey) {
    const auto r = runCommand(mapCommand(kAces, "--set beta=7"));
    EXPECT_EQ(r.exit_code, 1) << r.output;
    EXPECT_NE(r.output.find("beta"), std::string::npos) << r.output;
}

TEST(BadInputCli, NonNumericParticles) {
    const auto r = runCommand(mapCommand(kAces, "--particles many"));
    EXPECT_EQ(r.exit_code, 1) << r.output;
    EXPECT_NE(r.output.find("--particles"), std::string::npos) << r.output;
}

TEST(BadInputCli, UnknownConfigKeyNamesFileAndKey) {
    const auto cfg = tempFile("rbpf_bad_config.yaml", "filter:\n  nmae: basic\n");
    const auto r = runCommand(mapCommand(kAces, "--config " + shellQuote(cfg)));
    EXPECT_EQ(r.exit_code, 1) << r.output;
    EXPECT_NE(r.output.find(cfg.string()), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("filter.nmae"), std::string::npos) << r.output;
}

TEST(BadInputCli, UnknownOptionAndCommand) {
    EXPECT_EQ(runCommand(rbpfExe() + " map " + shellQuote(kAces) + " --bogus").exit_code, 1);
    EXPECT_EQ(runCommand(rbpfExe() + " frobnicate").exit_code, 1);
    EXPECT_EQ(runCommand(rbpfExe()).exit_code, 1);
}

TEST(BadInputCli, MissingOutFolder) {
    const auto r = runCommand(rbpfExe() + " map " + shellQuote(kAces) + " --quiet");
    EXPECT_EQ(r.exit_code, 1) << r.output;
    EXPECT_NE(r.output.find("--out"), std::string::npos) << r.output;
}

}  // namespace

namespace {

/// Times `needle` occurs in `text`.
std::size_t occurrences(const std::string& text, const std::string& needle) {
    std::size_t n = 0;
    for (auto at = text.find(needle); at != std::string::npos; at = text.find(needle, at + 1)) ++n;
    return n;
}

// Issue 24, bug 7: a text file that is no log (like /etc/hostname) is named so, once, by every
// command, in the words of the reader (the GUI shows the same message).
TEST(BadInputCli, TextFileThatIsNoLogIsOfNoKnownFormat) {
    const auto p = tempFile("hostname", "build-host\n");
    const std::string expected =
        p.string() + ": unknown log format: neither CARMEN text nor an MRPT rawlog";
    for (const std::string& command :
         {rbpfExe() + " info " + shellQuote(p.string()), mapCommand(p.string())}) {
        const auto r = runCommand(command);
        EXPECT_EQ(r.exit_code, 2) << command << "\n" << r.output;
        EXPECT_EQ(occurrences(r.output, expected), 1u) << command << "\n" << r.output;
        EXPECT_EQ(r.output.find("no laser scans"), std::string::npos) << r.output;
    }
}

}  // namespace
