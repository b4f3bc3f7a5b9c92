#pragma once
// A parameter value as JSON (report.json's filter.params, `rbpf filters --json`).

#include <rbpf/core/Params.h>

#include <nlohmann/json_fwd.hpp>

namespace rbpf::exporter {

/// true/false, an integer, a number (null when not finite) or a string.
nlohmann::ordered_json paramJson(const ParamValue& v);

}  // namespace rbpf::exporter
