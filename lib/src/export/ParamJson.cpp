#include <rbpf/export/ParamJson.h>

#include <nlohmann/json.hpp>

namespace rbpf::exporter {

nlohmann::ordered_json paramJson(const ParamValue& v) {
    return std::visit([](const auto& x) { return nlohmann::ordered_json(x); }, v);
}

}  // namespace rbpf::exporter
