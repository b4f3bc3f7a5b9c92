#include <rbpf/core/ConfigValue.h>

#include <rbpf/core/Errors.h>
#include <rbpf/core/NumberText.h>

#include <mrpt/containers/yaml.h>

#include <algorithm>

namespace rbpf::config {

double toReal(const std::string& text, const std::string& where) {
    const auto v = parseFinite(text);
    if (!v) throw ConfigError(where + ": '" + text + "' is not a number");
    return *v;
}

long long toInteger(const std::string& text, const std::string& where, long long lo, long long hi) {
    const auto v = parseInteger(text);
    if (v && *v >= lo && *v <= hi) return *v;
    constexpr long long kMin = std::numeric_limits<long long>::min();
    constexpr long long kMax = std::numeric_limits<long long>::max();
    std::string range;
    if (lo != kMin && hi != kMax)
        range = " in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
    else if (lo != kMin)
        range = " >= " + std::to_string(lo);
    else if (hi != kMax)
        range = " <= " + std::to_string(hi);
    throw ConfigError(where + ": '" + text + "' is not an integer" + range);
}

bool toBool(const std::string& text, const std::string& where) {
    if (const auto b = parseBoolean(text)) return *b;
    throw ConfigError(where + ": '" + text + "' is not a boolean");
}

std::string toChoice(const std::string& text, const std::string& where,
                     const std::vector<std::string>& choices) {
    if (std::find(choices.begin(), choices.end(), text) != choices.end()) return text;
    std::string list;
    for (const auto& c : choices) list += (list.empty() ? "" : ", ") + c;
    throw ConfigError(where + ": '" + text + "' is not one of: " + list);
}

void unknownKey(const std::string& where, const std::vector<std::string>& known) {
    std::string list;
    for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
    throw ConfigError(where + ": unknown key (known: " + list + ")");
}

std::string scalar(const mrpt::containers::yaml& node, const std::string& where) {
    if (!node.isScalar()) throw ConfigError(where + ": must be a scalar");
    return node.as<std::string>();
}

void forEachKey(
    const mrpt::containers::yaml& node, const std::string& key_path,
    const std::function<void(const std::string&, const std::string&, const std::string&)>& scalar,
    const std::function<bool(const std::string&, const mrpt::containers::yaml&,
                             const std::string&)>& other) {
    if (node.isNullNode()) return;
    if (!node.isMap()) throw ConfigError(key_path + ": must be a mapping of keys");
    for (const auto& kv : node.asMap()) {
        const std::string key = kv.first.as<std::string>();
        const std::string where = key_path + "." + key;
        if (other && other(key, kv.second, where)) continue;
        scalar(key, config::scalar(kv.second, where), where);
    }
}

}  // namespace rbpf::config
