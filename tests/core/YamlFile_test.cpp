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

// Text YAML does not allow, and what MRPT's yaml class cannot hold, each in one line naming the
// file and, where there is one, the line.
TEST(ReadYamlFile, InvalidYamlNamesTheFileInOneLine) {
    test::TempDir dir;
    const struct {
        std::string text;
        const char* expected;
    } cases[] = {
        {std::string("a: 1\nname: x\0y\n", 15),
         ":2: not valid YAML: control character 0x00 (column 8)"},
        {"a: 1\nb: 2\nname: \xff\xfe\n", ":3: not valid YAML: not UTF-8 text"},
        {"a: \xc0\xaf\n", ":1: not valid YAML: not UTF-8 text"},  // an overlong '/'
        {"filter:\n  ? [a, b]\n  : 1\n", ": not valid YAML: /filter: a key must be a scalar"},
        {"a: *nowhere\n", ":1: not valid YAML: invalid alias (column 5)"},
    };
    for (const auto& c : cases) {
        const std::string path = dir.write("bad.yaml", c.text);
        try {
            readYamlFile(path, "config file");
            ADD_FAILURE() << "accepted: " << c.text;
        } catch (const ConfigError& e) {
            EXPECT_EQ(std::string(e.what()), path + c.expected);
        }
    }
    try {
        readYamlFile(dir.write("data.yaml", "a: 1\nb: \x01\n"), "data", true);
        FAIL() << "accepted";
    } catch (const IoError& e) {
        EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << e.what();
    }
}

// Aliases of aliases ("billion laughs"): 12 short lines that expand to 10^12 values, which
// resolving would try to build in memory. Refused, counted without expanding.
TEST(ReadYamlFile, AliasesExpandingBeyondAnyConfigAreRefused) {
    test::TempDir dir;
    std::string text = "a0: &a0 [x, x, x, x, x, x, x, x, x, x]\n";
    for (int i = 1; i < 12; ++i) {
        text += "a" + std::to_string(i) + ": &a" + std::to_string(i) + " [";
        for (int k = 0; k < 10; ++k) text += (k ? ", *a" : "*a") + std::to_string(i - 1);
        text += "]\n";
    }
    const std::string path = dir.write("laughs.yaml", text);
    try {
        readYamlFile(path, "config file");
        FAIL() << "accepted";
    } catch (const ConfigError& e) {
        EXPECT_EQ(std::string(e.what()),
                  path +
                      ": not valid YAML for a configuration: its aliases expand to more than "
                      "100000 values");
    }
}

// Valid YAML MRPT's own reader fails on (with an assertion, leaking its parser): anchors and
// aliases, merge keys, a key with no value. All read as YAML means them.
TEST(ReadYamlFile, AnchorsAliasesMergeKeysAndEmptyValuesRead) {
    test::TempDir dir;
    const auto doc = readYamlFile(dir.write("anchors.yaml",
                                            "common: &common {resolution: 0.1, beta: 0.6}\n"
                                            "filter:\n  params:\n    <<: *common\n    beta: 0.7\n"
                                            "other: *common\nempty:\nquoted: \"~\"\n"),
                                  "config file");
    EXPECT_EQ(doc["filter"]["params"]["resolution"].as<double>(), 0.1);
    EXPECT_EQ(doc["filter"]["params"]["beta"].as<double>(), 0.7);
    EXPECT_EQ(doc["other"]["beta"].as<std::string>(), "0.6");
    EXPECT_TRUE(doc["empty"].isNullNode());
    EXPECT_EQ(doc["quoted"].as<std::string>(), "~");
}

// MRPT's reader alone stops at a syntax error and returns what it read before it, and libfyaml
// prints its report to stderr naming a memory address: both must give way to one error naming
// the file and the line, with nothing printed.
TEST(ReadYamlFile, SyntaxErrorsNameTheFileAndLineAndKeepNothing) {
    test::TempDir dir;
    const struct {
        const char* text;
        const char* expected;
    } cases[] = {
        {"name: x\nfilters: [basic, annealed-ga\nseeds: [1]\n",
         ":4: not valid YAML: flow sequence without a closing bracket (column 1)"},
        {"a: 1\nb: {c: 2\nd: 4\n", ":3: not valid YAML: missing comma in flow mapping (column 2)"},
        {"seeds: [1]\nparticles: [8]\nseeds: [2]\n",
         ":3: not valid YAML: duplicate key (column 1)"},
        {"a: \"open\n",
         ":1: not valid YAML: double-quoted scalar without closing quote (column 5)"},
    };
    for (const auto& c : cases) {
        const std::string path = dir.write("syntax.yaml", c.text);
        testing::internal::CaptureStderr();
        try {
            readYamlFile(path, "bench spec");
            ADD_FAILURE() << "accepted: " << c.text;
        } catch (const ConfigError& e) {
            EXPECT_EQ(std::string(e.what()), path + c.expected);
        }
        EXPECT_EQ(testing::internal::GetCapturedStderr(), "") << c.text;
    }
    // The same checks for data files, as IoError; and valid files still read whole.
    EXPECT_THROW(readYamlFile(dir.write("map.yaml", "image: m.pgm\nimage: n.pgm\n"), "map", true),
                 IoError);
    const auto doc = readYamlFile(dir.write("ok.yaml", "a: [1, 2]\nb: {c: 3}\n"), "spec");
    EXPECT_EQ(doc["a"].asSequence().size(), 2u);
    EXPECT_EQ(doc["b"]["c"].as<int>(), 3);
}

// A file with no document in it is valid YAML: the user's empty config means "no settings".
TEST(ReadYamlFile, EmptyAndCommentOnlyFilesAreNullDocuments) {
    test::TempDir dir;
    for (const char* text : {"", "# settings to come\n", "\n\n   \n"}) {
        testing::internal::CaptureStderr();
        const auto doc = readYamlFile(dir.write("empty.yaml", text), "sim config");
        EXPECT_TRUE(doc.isNullNode()) << '"' << text << '"';
        EXPECT_EQ(testing::internal::GetCapturedStderr(), "") << '"' << text << '"';
    }
}

}  // namespace
}  // namespace rbpf
