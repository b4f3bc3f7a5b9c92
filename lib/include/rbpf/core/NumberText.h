#pragma once

// Numbers and booleans from user text (config values, command-line options, log fields), one
// rule for every reader: the whole text is one value, nothing before or after it. The callers
// turn an empty result into their own message naming the file, line, key or option. And the one
// way back from a number to short text, for messages, listings and tables.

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

/// `v` in at most `significant` significant digits, trailing zeros dropped (printf's %g):
/// 0.05, 1e-09, 910, 1121.51.
std::string formatNumber(double v, int significant = 6);
/// `v` in the fewest significant digits (15 to 17) that read back as the same double: for
/// values a user or a file will read in again (parameters, --print-config).
std::string formatExact(double v);

}  // namespace rbpf
