#pragma once
// `rbpf map`'s report.json read back by the bench (nlohmann::json).

#include <nlohmann/json.hpp>

#include <initializer_list>
#include <string>

namespace rbpf::bench {

/// Parses report.json at `path`. Throws IoError naming the file when it cannot be read or is
/// not JSON.
nlohmann::json readReportJson(const std::string& path);

/// The number at `path` (object keys) under `j`: NaN when a key is missing or the value is not a
/// number (null, as non-finite figures are written); a boolean reads as 0 or 1.
double numberAt(const nlohmann::json& j, std::initializer_list<const char*> path);

}  // namespace rbpf::bench
