// readYamlFile's errors, and mrptMessage, the one line of an MRPT exception shown to users.
#include <rbpf/core/Errors.h>
#include <rbpf/core/YamlFile.h>

#include <gtest/gtest.h>
#include <mrpt/containers/yaml.h>

#include "TempDir.h"

#include <string>

namespace rbpf {
namespace {

TEST(MrptMessage, KeepsTheMessageLineOfAnMrptExceptionAndTheFirstLineOfOthers) {
    const std::string mrpt =
        "==== MRPT exception ====\nMessage:  Unexpected empty scalar?!\nLocation: yaml.cpp:980\n"
        "Call stack backtrace:\n[0 ]     0x7f30719be65d\n";
    EXPECT_EQ(mrptMessage(mrpt), "Unexpected empty scalar?!");
    EXPECT_EQ(mrptMessage("Message: at the end"), "at the end");
    EXPECT_EQ(mrptMessage("first line\nsecond line"), "first line");
    EXPECT_EQ(mrptMessage("one line"), "one line");
}

TEST(ReadYamlFile, InvalidYamlNamesTheFileInOneLine) {
    test::TempDir dir;
    const std::string path = dir.write("bad.yaml", "simulated: true\nteleop:\n");
    try {
        readYamlFile(path, "config file");
        FAIL() << "accepted";
    } catch (const ConfigError& e) {
        const std::string what = e.what();
        EXPECT_EQ(what.rfind(path + ": not valid YAML: ", 0), 0u) << what;
        EXPECT_EQ(what.find('\n'), std::string::npos) << what;
        EXPECT_EQ(what.find("MRPT exception"), std::string::npos) << what;
    }
    try {
        readYamlFile(dir.write("data.yaml", "a: 1\nb:\n"), "data", true);
        FAIL() << "accepted";
    } catch (const IoError& e) {
        EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << e.what();
    }
}

}  // namespace
}  // namespace rbpf
