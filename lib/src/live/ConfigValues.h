#pragma once

// Scalar values of the live YAML sections, checked; every error names the key path `where`.

#include <rbpf/core/Errors.h>

#include <cstdlib>
#include <string>

namespace rbpf::live::detail {

inline double toDouble(const std::string& text, const std::string& where) {
    char* end = nullptr;
    const double v = std::strtod(text.c_str(), &end);
    if (text.empty() || *end != '\0') throw ConfigError(where + ": '" + text + "' is not a number");
    return v;
}

inline std::size_t toCount(const std::string& text, const std::string& where) {
    char* end = nullptr;
    const long long v = std::strtoll(text.c_str(), &end, 10);
    if (text.empty() || *end != '\0' || v < 0)
        throw ConfigError(where + ": '" + text + "' is not a non-negative integer");
    return static_cast<std::size_t>(v);
}

inline bool toBool(const std::string& text, const std::string& where) {
    if (text == "true" || text == "True" || text == "1") return true;
    if (text == "false" || text == "False" || text == "0") return false;
    throw ConfigError(where + ": '" + text + "' is not a boolean");
}

}  // namespace rbpf::live::detail
