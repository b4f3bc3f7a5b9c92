// Every subcommand answers --help with its usage on stdout and exit 0, and the top level lists
// every subcommand. The front door loads nothing of the project or MRPT, and only `rbpf live`'s
// tool loads MRPT's hwdrivers (docs/ARCHITECTURE.md).
#include <RunCommand.h>

#include <gtest/gtest.h>

#include <regex>

#include <string>

using rbpf::test::rbpfExe;
using rbpf::test::runCommand;

namespace {

const char* const kCommands[] = {"map",     "eval", "convert", "info",
                                 "filters", "sim",  "live",    "bench"};

TEST(HelpCli, EverySubcommandPrintsItsUsage) {
    for (const std::string c : kCommands) {
        const auto r = runCommand(rbpfExe() + " " + c + " --help");
        EXPECT_EQ(r.exit_code, 0) << c << ": " << r.output;
        EXPECT_NE(r.output.find("usage: rbpf " + c + " "), std::string::npos)
            << c << ": " << r.output;
    }
}

TEST(HelpCli, TopLevelListsEverySubcommand) {
    const auto r = runCommand(rbpfExe() + " --help");
    EXPECT_EQ(r.exit_code, 0) << r.output;
    for (const std::string c : kCommands)
        EXPECT_NE(r.output.find("\n  " + c + " "), std::string::npos) << c << ": " << r.output;
    EXPECT_EQ(runCommand(rbpfExe()).exit_code, 1) << "no command is a usage error";
}

/// The shared libraries `ldd` lists for an executable.
std::string libraries(const std::string& exe) { return runCommand("ldd " + exe).output; }

TEST(HelpCli, EachCommandLoadsOnlyWhatItNeeds) {
    const std::string front = libraries(rbpfExe());
    EXPECT_EQ(front.find("libmrpt"), std::string::npos) << front;
    EXPECT_EQ(front.find("librbpf"), std::string::npos) << front;
    const std::string libexec = std::string(RBPF_BIN_DIR) + "/../libexec/";
    const std::string tools = libraries(libexec + "rbpf-tools");
    EXPECT_NE(tools.find("librbpf-core"), std::string::npos) << tools;
    EXPECT_EQ(tools.find("libmrpt-hwdrivers"), std::string::npos) << tools;
    EXPECT_EQ(tools.find("librbpf-live"), std::string::npos) << tools;
    // map, eval, info and filters: MRPT's observation and map classes (and the OpenCV codecs,
    // GDAL... they bring) only through rbpf-mrpt, opened for a rawlog.
    for (const char* heavy : {"libmrpt-obs", "libmrpt-maps", "libopencv_imgcodecs", "librbpf-mrpt"})
        EXPECT_EQ(tools.find(heavy), std::string::npos) << heavy << " in " << tools;
    const std::string lab = libraries(libexec + "rbpf-lab");
    EXPECT_NE(lab.find("librbpf-mrpt"), std::string::npos) << lab;
    EXPECT_EQ(lab.find("libmrpt-hwdrivers"), std::string::npos) << lab;
    const std::string live = libraries(libexec + "rbpf-live");
    EXPECT_NE(live.find("libmrpt-hwdrivers"), std::string::npos) << live;
}

TEST(HelpCli, VersionIsPrinted) {
    const auto r = runCommand(rbpfExe() + " --version");
    EXPECT_EQ(r.exit_code, 0) << r.output;
    EXPECT_TRUE(std::regex_search(
        r.output, std::regex("^rbpf [0-9]+\\.[0-9]+\\.[0-9]+ \\(RBPF Studio\\)\n$")))
        << r.output;
}

TEST(HelpCli, UnknownCommandIsAUsageError) {
    const auto r = runCommand(rbpfExe() + " mpa in.log");
    EXPECT_EQ(r.exit_code, 1) << r.output;
    EXPECT_NE(r.output.find("unknown command 'mpa'"), std::string::npos) << r.output;
}

}  // namespace
