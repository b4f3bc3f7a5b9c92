#pragma once

// Scalar values of the live YAML sections, checked; every error names the key path `where`.

#include <rbpf/core/Errors.h>
#include <rbpf/core/NumberText.h>

#include <string>

namespace rbpf::live::detail {

inline double toDouble(const std::string& text, const std::string& where) {
    const auto v = parseFinite(text);
    if (!v) throw ConfigError(where + ": '" + text + "' is not a number");
    return *v;
}

inline std::size_t toCount(const std::string& text, const std::string& where) {
    const auto v = parseInteger(text);
    if (!v || *v < 0) throw ConfigError(where + ": '" + text + "' is not a non-negative integer");
    return static_cast<std::size_t>(*v);
}

inline bool toBool(const std::string& text, const std::string& where) {
    if (const auto b = parseBoolean(text)) return *b;
    throw ConfigError(where + ": '" + text + "' is not a boolean");
}

}  // namespace rbpf::live::detail
