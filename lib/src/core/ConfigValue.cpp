#include <rbpf/core/ConfigValue.h>

#include <rbpf/core/Errors.h>
#include <rbpf/core/NumberText.h>

#include <mrpt/containers/yaml.h>

#include <algorithm>
#include <cctype>
#include <cstdint>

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

std::string yamlScalar(const std::string& text) {
    // Plain only for what no YAML reader takes for anything else: a word of letters, digits and
    // ._+-/ that does not start with a character YAML gives a meaning, and is not a null or a
    // boolean spelled otherwise.
    const bool word = !text.empty() && std::all_of(text.begin(), text.end(), [](char c) {
        return std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '_' || c == '+' ||
               c == '-' || c == '/';
    });
    static const std::vector<std::string> kSpecial = {"~", "null", "Null", "NULL"};
    if (word && text.front() != '-' &&
        std::find(kSpecial.begin(), kSpecial.end(), text) == kSpecial.end())
        return text;
    std::string out = "\"";
    for (const char c : text) {
        const auto u = static_cast<unsigned char>(c);
        if (c == '"' || c == '\\') {
            out += '\\';
            out += c;
        } else if (u < 0x20 || u == 0x7F) {
            static const char kHex[] = "0123456789ABCDEF";
            out += "\\x";
            out += kHex[u >> 4];
            out += kHex[u & 0xF];
        } else {
            out += c;
        }
    }
    return out + "\"";
}

bool isUtf8(const std::string& text) {
    std::size_t i = 0;
    while (i < text.size()) {
        const auto c = static_cast<unsigned char>(text[i]);
        std::size_t extra = 0;
        std::uint32_t cp = 0;
        if (c < 0x80) {
            ++i;
            continue;
        } else if ((c & 0xE0) == 0xC0) {
            extra = 1;
            cp = c & 0x1F;
        } else if ((c & 0xF0) == 0xE0) {
            extra = 2;
            cp = c & 0x0F;
        } else if ((c & 0xF8) == 0xF0) {
            extra = 3;
            cp = c & 0x07;
        } else {
            return false;
        }
        if (i + extra >= text.size()) return false;  // cut short
        for (std::size_t k = 1; k <= extra; ++k) {
            const auto d = static_cast<unsigned char>(text[i + k]);
            if ((d & 0xC0) != 0x80) return false;
            cp = (cp << 6) | (d & 0x3F);
        }
        // Overlong forms, surrogates and code points beyond Unicode's range are not UTF-8.
        static const std::uint32_t kLeast[] = {0, 0x80, 0x800, 0x10000};
        if (cp < kLeast[extra] || (cp >= 0xD800 && cp <= 0xDFFF) || cp > 0x10FFFF) return false;
        i += extra + 1;
    }
    return true;
}

}  // namespace rbpf::config
