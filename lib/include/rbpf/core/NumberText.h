#pragma once

// Numbers and booleans from user text (config values, command-line options, log fields), one
// rule for every reader: the whole text is one value, nothing before or after it. The callers
// turn an empty result into their own message naming the file, line, key or option.

#include <optional>
#include <string>

namespace rbpf {

/// A finite double: no empty text, no surrounding characters, no overflow, no nan or inf.
std::optional<double> parseFinite(const std::string& text);
/// As parseFinite, but "nan" and "inf" are accepted (CARMEN range fields mark invalid beams so).
std::optional<double> parseReal(const std::string& text);
/// A base-10 integer that fits a long long.
std::optional<long long> parseInteger(const std::string& text);
/// true / false, yes / no, on / off (any case), 1 / 0.
std::optional<bool> parseBoolean(const std::string& text);

}  // namespace rbpf
