#include <rbpf/export/JsonWriter.h>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

using rbpf::exporter::jsonQuote;
using rbpf::exporter::JsonWriter;

TEST(JsonWriter, CompactNestedDocument) {
    JsonWriter w(0);
    w.beginObject();
    w.key("a").value(1);
    w.key("b").beginArray().value(1.5).value(std::nan("")).value("x\"y\n").endArray();
    w.key("c").beginObject().endObject();
    w.key("d").beginArray().endArray();
    w.key("e").value(true).key("f").null();
    w.endObject();
    EXPECT_EQ(w.str(), R"({"a":1,"b":[1.5,null,"x\"y\n"],"c":{},"d":[],"e":true,"f":null})");
    EXPECT_TRUE(w.complete());
}

TEST(JsonWriter, PrettyPrintsWithIndent) {
    JsonWriter w(2);
    w.beginObject().key("k").beginArray().value(1).value(2).endArray().key("s").value("v");
    w.endObject();
    EXPECT_EQ(w.str(), "{\n  \"k\": [\n    1,\n    2\n  ],\n  \"s\": \"v\"\n}");
}

TEST(JsonWriter, NonFiniteNumbersAreNull) {
    JsonWriter w(0);
    w.beginArray()
        .value(std::numeric_limits<double>::infinity())
        .value(-std::numeric_limits<double>::infinity())
        .value(std::numeric_limits<double>::quiet_NaN())
        .endArray();
    EXPECT_EQ(w.str(), "[null,null,null]");
}

TEST(JsonWriter, NumbersReadBackExactly) {
    for (const double v : {0.1, 1.0 / 3.0, -2.5e-300, 1e300, 123456789.125, -0.0}) {
        JsonWriter w(0);
        w.value(v);
        EXPECT_EQ(std::strtod(w.str().c_str(), nullptr), v) << w.str();
    }
    JsonWriter w(0);
    w.beginArray().value(0.1).value(2.0).value(std::uint64_t{18446744073709551615u});
    w.value(std::int64_t{-9223372036854775807 - 1}).value(std::size_t{7}).value(3u).endArray();
    EXPECT_EQ(w.str(), "[0.1,2,18446744073709551615,-9223372036854775808,7,3]");
}

TEST(JsonWriter, EscapesStrings) {
    EXPECT_EQ(jsonQuote("a\\b\"c"), R"("a\\b\"c")");
    EXPECT_EQ(jsonQuote("\t\r\b\f"), R"("\t\r\b\f")");
    EXPECT_EQ(jsonQuote(std::string("\x01\x1f", 2)), R"("\u0001\u001f")");
    EXPECT_EQ(jsonQuote("caf\xc3\xa9 /"), "\"caf\xc3\xa9 /\"");  // UTF-8 passes through
}

TEST(JsonWriter, MisuseThrows) {
    {
        JsonWriter w;
        w.beginObject();
        EXPECT_THROW(w.value(1), std::logic_error);  // no key
    }
    {
        JsonWriter w;
        w.beginArray();
        EXPECT_THROW(w.key("k"), std::logic_error);  // key in an array
        EXPECT_THROW(w.endObject(), std::logic_error);
    }
    {
        JsonWriter w;
        w.beginObject().key("k");
        EXPECT_THROW(w.endObject(), std::logic_error);  // key without value
        EXPECT_FALSE(w.complete());
    }
    {
        JsonWriter w;
        w.value(1);
        EXPECT_THROW(w.value(2), std::logic_error);  // second root
        EXPECT_THROW(w.endArray(), std::logic_error);
    }
}
