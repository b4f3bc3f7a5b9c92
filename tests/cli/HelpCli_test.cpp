// Every subcommand answers --help with its usage on stdout and exit 0, and the top level lists
// every subcommand.
#include <RunCommand.h>

#include <gtest/gtest.h>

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

}  // namespace
