// The one rule for numbers and booleans in user text, and the one way back
// (rbpf/core/NumberText.h).
#include <rbpf/core/NumberText.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <random>
#include <string>

using rbpf::formatNumber;
using rbpf::parseBoolean;
using rbpf::parseFinite;
using rbpf::parseInteger;
using rbpf::parseReal;

TEST(NumberText, FiniteTakesTheWholeTextAsOneNumber) {
    EXPECT_EQ(parseFinite("1.5"), 1.5);
    EXPECT_EQ(parseFinite("-2e3"), -2000.0);
    EXPECT_EQ(parseFinite("0"), 0.0);
    const auto tiny = parseFinite("1e-400");
    ASSERT_TRUE(tiny.has_value()) << "underflow is a tiny number, not an error";
    EXPECT_GE(*tiny, 0.0);
    EXPECT_LT(*tiny, 1e-300);
    for (const char* bad :
         {"", " 1", "1 ", "1.5x", "0.1.2", "x", "nan", "inf", "-inf", "1e999", "-1e999", "1,5"})
        EXPECT_FALSE(parseFinite(bad).has_value()) << "'" << bad << "'";
}

TEST(NumberText, RealAlsoTakesNanAndInfButNotOverflow) {
    EXPECT_TRUE(std::isnan(parseReal("nan").value_or(0.0)));
    EXPECT_TRUE(std::isinf(parseReal("inf").value_or(0.0)));
    EXPECT_EQ(parseReal("3.25"), 3.25);
    EXPECT_FALSE(parseReal("1e999").has_value()) << "overflow is not 'inf'";
    EXPECT_FALSE(parseReal("nan2").has_value());
    EXPECT_FALSE(parseReal("").has_value());
}

TEST(NumberText, RealReadsEveryTextAsStrtodInTheCLocaleReadsIt) {
    // Numbers as logs and configs write them: fixed, shortest, exponent, subnormal, signed; the
    // value must be strtod's to the bit.
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> mantissa(-1.0, 1.0);
    std::uniform_int_distribution<int> exponent(-320, 308);
    const char* const formats[] = {"%.17g", "%.6f", "%g", "%.3e", "%.0f", "%a"};
    int compared = 0;
    for (int n = 0; n < 20000; ++n) {
        const double v = std::ldexp(mantissa(rng), exponent(rng));
        for (const char* f : formats) {
            char text[128];
            std::snprintf(text, sizeof text, f, v);
            const auto got = parseReal(text);
            const double want = std::strtod(text, nullptr);
            ASSERT_TRUE(got.has_value()) << text;
            ASSERT_EQ(std::memcmp(&*got, &want, sizeof want), 0) << text;
            ++compared;
        }
    }
    EXPECT_GT(compared, 100000);
    // What from_chars does not read whole still reads as before: a '+' sign, hexadecimal
    // without "%a"'s prefix case, the names strtod knows.
    for (const char* text :
         {"+1.5", "+0", "0X1P-3", "INF", "Infinity", "-NaN", "1e-400", "-4e-320"}) {
        const auto got = parseReal(text);
        ASSERT_TRUE(got.has_value()) << text;
        const double want = std::strtod(text, nullptr);
        EXPECT_TRUE(std::memcmp(&*got, &want, sizeof want) == 0 ||
                    (std::isnan(want) && std::isnan(*got)))
            << text;
    }
    EXPECT_FALSE(parseReal("1.8e308").has_value()) << "overflow, after from_chars declined it";
}

TEST(NumberText, IntegerIsBaseTenAndMustFit) {
    EXPECT_EQ(parseInteger("42"), 42);
    EXPECT_EQ(parseInteger("-7"), -7);
    EXPECT_EQ(parseInteger("9223372036854775807"), 9223372036854775807LL);
    for (const char* bad : {"", " 5", "5 ", "4.0", "1e3", "0x10", "12abc", "9223372036854775808",
                            "-99999999999999999999"})
        EXPECT_FALSE(parseInteger(bad).has_value()) << "'" << bad << "'";
}

TEST(NumberText, BooleanWordsInAnyCase) {
    for (const char* yes : {"true", "True", "TRUE", "yes", "on", "1"})
        EXPECT_EQ(parseBoolean(yes), true) << yes;
    for (const char* no : {"false", "False", "no", "off", "OFF", "0"})
        EXPECT_EQ(parseBoolean(no), false) << no;
    for (const char* bad : {"", "2", "y", "truee", " true"})
        EXPECT_FALSE(parseBoolean(bad).has_value()) << "'" << bad << "'";
}

TEST(NumberText, FormatNumberIsShortAndReadsBack) {
    EXPECT_EQ(formatNumber(0.05), "0.05");
    EXPECT_EQ(formatNumber(1121.51), "1121.51");
    EXPECT_EQ(formatNumber(1e-9), "1e-09");
    EXPECT_EQ(formatNumber(910.0), "910");
    EXPECT_EQ(formatNumber(-0.446), "-0.446");
    EXPECT_EQ(formatNumber(1844674407370.96), "1.84467e+12");  // 6 significant digits
    EXPECT_EQ(formatNumber(1.0 / 3.0, 10), "0.3333333333");
    EXPECT_EQ(formatNumber(0.9716, 10), "0.9716");
    // What it prints parses back as the same value, to the digits asked for.
    for (const double v : {0.1, 12.5, 81.83, 2.38 / 2.449489743, 1e5})
        EXPECT_NEAR(parseFinite(formatNumber(v, 10)).value_or(-1.0), v, 1e-9 * std::fabs(v));
}

TEST(NumberText, ANulByteIsNotTheEndOfTheText) {
    // A corrupt file can hold NUL bytes; the value is the whole text, NUL and all.
    const std::string one_nul("1.5\0", 4), nul_then_digits(
                                               "15\0"
                                               "9",
                                               4);
    EXPECT_FALSE(parseFinite(one_nul).has_value());
    EXPECT_FALSE(parseReal(one_nul).has_value());
    EXPECT_FALSE(parseInteger(nul_then_digits).has_value());
    EXPECT_FALSE(parseInteger(std::string("7\0", 2)).has_value());
}
