#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

namespace rbpf::bench {

/// A parsed JSON value, enough to read `rbpf map`'s report.json. Null, missing members and
/// non-numbers read as NaN through number().
struct JsonValue {
    enum class Type { Null, Bool, Number, String, Array, Object } type = Type::Null;
    double num = 0.0;
    bool boolean = false;
    std::string str;
    std::vector<JsonValue> items;
    std::map<std::string, JsonValue> members;

    /// The member `key` of an object, or a Null value.
    const JsonValue& operator[](const std::string& key) const;
    double number() const;
};

/// Parses `text`; throws IoError naming `source` and the byte offset on a syntax error.
JsonValue parseJson(const std::string& text, const std::string& source);

}  // namespace rbpf::bench
