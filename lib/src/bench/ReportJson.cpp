#include "ReportJson.h"

#include <rbpf/core/Errors.h>

#include <fstream>
#include <limits>

namespace rbpf::bench {

nlohmann::json readReportJson(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw IoError(path + ": cannot read");
    try {
        return nlohmann::json::parse(in);
    } catch (const nlohmann::json::parse_error& e) {
        throw IoError(path + ": not JSON: " + e.what());
    }
}

double numberAt(const nlohmann::json& j, std::initializer_list<const char*> path) {
    const nlohmann::json* v = &j;
    for (const char* key : path) {
        if (!v->is_object()) return std::numeric_limits<double>::quiet_NaN();
        const auto it = v->find(key);
        if (it == v->end()) return std::numeric_limits<double>::quiet_NaN();
        v = &*it;
    }
    if (v->is_boolean()) return v->get<bool>() ? 1.0 : 0.0;
    if (v->is_number()) return v->get<double>();
    return std::numeric_limits<double>::quiet_NaN();
}

}  // namespace rbpf::bench
