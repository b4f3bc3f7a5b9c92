#include "JsonReader.h"

#include <rbpf/core/Errors.h>

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace {

using rbpf::bench::JsonValue;
using rbpf::bench::parseJson;

TEST(JsonReader, ReadsAReportLikeDocument) {
    const JsonValue v = parseJson(
        R"({"totals": {"steps": 910, "wall_seconds": 5.57, "tiny": -1.5e-3},
            "steps": [{"n_eff": 2}, {"n_eff": null}], "name": "a\"b", "ok": true})",
        "report.json");
    EXPECT_EQ(v["totals"]["steps"].number(), 910.0);
    EXPECT_DOUBLE_EQ(v["totals"]["wall_seconds"].number(), 5.57);
    EXPECT_DOUBLE_EQ(v["totals"]["tiny"].number(), -1.5e-3);
    ASSERT_EQ(v["steps"].items.size(), 2u);
    EXPECT_EQ(v["steps"].items[0]["n_eff"].number(), 2.0);
    EXPECT_TRUE(std::isnan(v["steps"].items[1]["n_eff"].number())) << "null reads as NaN";
    EXPECT_TRUE(std::isnan(v["missing"].number()));
    EXPECT_EQ(v["name"].str, "a\"b");
    EXPECT_TRUE(v["ok"].boolean);
}

// Numbers follow the rule of every reader of user text: one finite number, nothing else.
TEST(JsonReader, BadNumbersNameTheSourceAndByte) {
    for (const std::string bad : {"[nan]", "[inf]", "[1e999]", "[1.2.3]", "[--1]", "[0x10]"}) {
        try {
            parseJson(bad, "r.json");
            FAIL() << bad << " parsed";
        } catch (const rbpf::IoError& e) {
            EXPECT_NE(std::string(e.what()).find("r.json: invalid JSON at byte "),
                      std::string::npos)
                << bad << ": " << e.what();
        }
    }
}

TEST(JsonReader, ANulByteAfterANumberIsAnError) {
    const std::string text("[1\0]", 4);
    try {
        parseJson(text, "r.json");
        FAIL() << "a NUL byte after 1 parsed";
    } catch (const rbpf::IoError& e) {
        EXPECT_NE(std::string(e.what()).find("r.json: invalid JSON at byte 2"), std::string::npos)
            << e.what();
    }
}

}  // namespace
