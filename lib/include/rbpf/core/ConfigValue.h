#pragma once
// The checked values of configuration keys: the one way the map, live, sim and bench configs,
// `--set` and the commands' options read a number, an integer or a boolean. Every error is a
// ConfigError "<where>: <what>", `where` naming the key as its reader does (a key path such as
// "filter.particles" or "lidar.baud", "option --seed"); the file readers put "<file>: " before
// it, so a message reads "live.yaml: teleop.max_angular: 'fast' is not a number".

#include <functional>
#include <limits>
#include <string>
#include <vector>

namespace mrpt::containers {
class yaml;
}

namespace rbpf::config {

/// A finite number (parseFinite).
double toReal(const std::string& text, const std::string& where);
/// A whole number in [lo, hi]: a fraction, a value out of range or an overflow is an error,
/// never a silent cast.
long long toInteger(const std::string& text, const std::string& where,
                    long long lo = std::numeric_limits<long long>::min(),
                    long long hi = std::numeric_limits<long long>::max());
/// true / false, yes / no, on / off (any case), 1 / 0.
bool toBool(const std::string& text, const std::string& where);
/// `text` when it is one of `choices`.
std::string toChoice(const std::string& text, const std::string& where,
                     const std::vector<std::string>& choices);

/// `text` as one YAML scalar that reads back as the same text: plain when it can be, otherwise
/// double-quoted with escapes (a filter name or a parameter's text written by --print-config).
std::string yamlScalar(const std::string& text);
/// Whether `text` is well-formed UTF-8 (YAML's encoding: a value that is not cannot be written
/// to a config and read back).
bool isUtf8(const std::string& text);

/// "<where>: unknown key (known: a, b, c)".
[[noreturn]] void unknownKey(const std::string& where, const std::vector<std::string>& known);

/// The scalar text of `node` ("<where>: must be a scalar" otherwise).
std::string scalar(const mrpt::containers::yaml& node, const std::string& where);

/// Calls `scalar(key, text, where)` for every key of the section `node` (where =
/// key_path.key). A left-out section has no keys. When `other(key, value, where)` is given it
/// sees each key first, whatever its value, and returns true for the keys it takes (a nested
/// mapping, checked there); any other value that is not a scalar is an error.
void forEachKey(
    const mrpt::containers::yaml& node, const std::string& key_path,
    const std::function<void(const std::string&, const std::string&, const std::string&)>& scalar,
    const std::function<bool(const std::string&, const mrpt::containers::yaml&,
                             const std::string&)>& other = {});

}  // namespace rbpf::config
