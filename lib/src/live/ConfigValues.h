#pragma once

// Values of the live YAML sections, checked; every error names the key path `where`.

#include <rbpf/core/Errors.h>
#include <rbpf/core/NumberText.h>

#include <mrpt/containers/yaml.h>

#include <functional>
#include <string>

namespace rbpf::live::detail {

inline double toDouble(const std::string& text, const std::string& where) {
    const auto v = parseFinite(text);
    if (!v) throw ConfigError(where + ": '" + text + "' is not a number");
    return *v;
}

/// A whole number in [lo, hi]: a fraction, a sign out of range or an overflow is an error, never
/// a silent cast.
inline long long toInteger(const std::string& text, const std::string& where, long long lo,
                           long long hi) {
    const auto v = parseInteger(text);
    if (!v || *v < lo || *v > hi)
        throw ConfigError(where + ": '" + text + "' is not an integer in [" + std::to_string(lo) +
                          ", " + std::to_string(hi) + "]");
    return *v;
}

inline bool toBool(const std::string& text, const std::string& where) {
    if (const auto b = parseBoolean(text)) return *b;
    throw ConfigError(where + ": '" + text + "' is not a boolean");
}

/// Calls `scalar(key, text, where)` for every key of the section `node` (where = key_path.key).
/// A left-out section has no keys. When `other(key, value, where)` is given it sees each key
/// first, whatever its value, and returns true for the keys it takes (a nested mapping, checked
/// there); any other value that is not a scalar is an error.
inline void forEachKey(
    const mrpt::containers::yaml& node, const std::string& key_path,
    const std::function<void(const std::string&, const std::string&, const std::string&)>& scalar,
    const std::function<bool(const std::string&, const mrpt::containers::yaml&,
                             const std::string&)>& other = {}) {
    if (node.isNullNode()) return;
    if (!node.isMap()) throw ConfigError(key_path + ": must be a mapping of keys");
    for (const auto& kv : node.asMap()) {
        const std::string key = kv.first.as<std::string>();
        const std::string where = key_path + "." + key;
        if (other && other(key, kv.second, where)) continue;
        if (!kv.second.isScalar()) throw ConfigError(where + ": must be a scalar");
        scalar(key, kv.second.as<std::string>(), where);
    }
}

}  // namespace rbpf::live::detail
