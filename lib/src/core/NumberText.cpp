#include <rbpf/core/NumberText.h>

#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace rbpf {

namespace {

// strtod and strtoll skip leading white space; a value must not.
bool startsClean(const std::string& text) {
    return !text.empty() && !std::isspace(static_cast<unsigned char>(text.front()));
}

// strtod and strtoll stop at a NUL byte as at the end; the value must reach the text's end.
bool readToEnd(const std::string& text, const char* end) {
    return end == text.c_str() + text.size();
}

}  // namespace

std::optional<double> parseReal(const std::string& text) {
    if (!startsClean(text)) return std::nullopt;
    // Decimal text (a log's numbers) by from_chars: correctly rounded, as strtod is, so the same
    // value, in any locale, and without strtod's cost. What it does not take whole (a sign '+',
    // hexadecimal, a value out of range) goes to strtod.
    double fast = 0.0;
    const char* const last = text.data() + text.size();
    const auto [ptr, ec] = std::from_chars(text.data(), last, fast);
    if (ec == std::errc() && ptr == last) return fast;
    char* end = nullptr;
    errno = 0;
    const double v = std::strtod(text.c_str(), &end);
    if (!readToEnd(text, end)) return std::nullopt;
    // ERANGE is overflow (+-HUGE_VAL) or underflow (a tiny value, kept).
    if (errno == ERANGE && std::isinf(v)) return std::nullopt;
    return v;
}

std::optional<double> parseFinite(const std::string& text) {
    const auto v = parseReal(text);
    if (!v || !std::isfinite(*v)) return std::nullopt;
    return v;
}

std::optional<long long> parseInteger(const std::string& text) {
    if (!startsClean(text)) return std::nullopt;
    char* end = nullptr;
    errno = 0;
    const long long v = std::strtoll(text.c_str(), &end, 10);
    if (!readToEnd(text, end) || errno == ERANGE) return std::nullopt;
    return v;
}

std::optional<bool> parseBoolean(const std::string& text) {
    std::string t = text;
    for (char& c : t) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (t == "true" || t == "yes" || t == "on" || t == "1") return true;
    if (t == "false" || t == "no" || t == "off" || t == "0") return false;
    return std::nullopt;
}

std::string formatNumber(double v, int significant) {
    char text[64];
    std::snprintf(text, sizeof text, "%.*g", significant, v);
    return text;
}

std::string formatExact(double v) {
    char text[64];
    for (int digits = 15; digits <= 17; ++digits) {
        std::snprintf(text, sizeof text, "%.*g", digits, v);
        if (std::strtod(text, nullptr) == v) break;
    }
    return text;
}

}  // namespace rbpf
