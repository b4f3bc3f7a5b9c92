#include "Args.h"
#include "Commands.h"

#include <rbpf/core/Errors.h>
#include <rbpf/core/NumberText.h>
#include <rbpf/export/ParamJson.h>
#include <rbpf/plugin/FilterRegistry.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <string>

namespace rbpf::cli {

namespace {

constexpr const char* kFiltersUsage =
    "usage: rbpf filters [--plugin-path DIR]... [--json]\n"
    "  lists every filter (built-in and plugins found in --plugin-path folders, RBPF_PLUGIN_PATH\n"
    "  and the installed plugin folder), its parameters, and warnings for rejected plugin files\n";

// Beyond these the spec means "unbounded" (ParamSpec's defaults are +-1e300).
constexpr double kUnbounded = 1e299;

const char* typeName(ParamSpec::Type t) {
    switch (t) {
        case ParamSpec::Type::Bool:
            return "bool";
        case ParamSpec::Type::Int:
            return "int";
        case ParamSpec::Type::Double:
            return "double";
        case ParamSpec::Type::String:
            return "string";
        case ParamSpec::Type::Enum:
            return "enum";
    }
    return "?";
}

bool isNumeric(ParamSpec::Type t) {
    return t == ParamSpec::Type::Int || t == ParamSpec::Type::Double;
}

// "range [0, 1]", "range [1, +inf)", "choices a|b", or "".
std::string constraint(const ParamSpec& s) {
    if (s.type == ParamSpec::Type::Enum) {
        std::string c;
        for (const auto& x : s.choices) c += (c.empty() ? "" : "|") + x;
        return "choices " + c;
    }
    if (!isNumeric(s.type) || (s.min <= -kUnbounded && s.max >= kUnbounded)) return "";
    const std::string lo = s.min <= -kUnbounded ? "(-inf" : "[" + formatNumber(s.min, 10);
    const std::string hi = s.max >= kUnbounded ? "+inf)" : formatNumber(s.max, 10) + "]";
    return "range " + lo + ", " + hi;
}

std::string pad(const std::string& s, std::size_t width) {
    return s.size() >= width ? s : s + std::string(width - s.size(), ' ');
}

void printText(const std::vector<plugin::FilterInfo>& filters) {
    if (filters.empty()) std::fputs("no filters found\n", stdout);
    for (const auto& f : filters) {
        std::printf("%s  (%s)\n", f.name.c_str(), f.origin.c_str());
        if (!f.description.empty()) std::printf("    %s\n", f.description.c_str());
        if (f.params.empty()) {
            std::fputs("    no parameters\n\n", stdout);
            continue;
        }
        std::size_t name_w = 0, default_w = 0;
        for (const auto& p : f.params) {
            name_w = std::max(name_w, p.name.size());
            default_w = std::max(default_w, toText(p.default_value).size());
        }
        std::fputs("    parameters:\n", stdout);
        for (const auto& p : f.params) {
            const std::string line = "      " + pad(p.name, name_w) + "  " +
                                     pad(typeName(p.type), 6) + "  default " +
                                     pad(toText(p.default_value), default_w) + "  " + constraint(p);
            const auto end = line.find_last_not_of(' ');
            std::printf("%s\n", line.substr(0, end + 1).c_str());
            if (!p.description.empty()) std::printf("          %s\n", p.description.c_str());
        }
        std::fputs("\n", stdout);
    }
}

void printJson(const std::vector<plugin::FilterInfo>& filters,
               const std::vector<plugin::PluginDiagnostic>& diagnostics) {
    using Json = nlohmann::ordered_json;
    Json j;
    Json& list = j["filters"] = Json::array();
    for (const auto& f : filters) {
        Json params = Json::array();
        for (const auto& p : f.params) {
            Json q;
            q["name"] = p.name;
            q["type"] = typeName(p.type);
            q["default"] = exporter::paramJson(p.default_value);
            if (isNumeric(p.type)) {
                q["min"] = p.min <= -kUnbounded ? Json(nullptr) : Json(p.min);
                q["max"] = p.max >= kUnbounded ? Json(nullptr) : Json(p.max);
            }
            if (p.type == ParamSpec::Type::Enum) q["choices"] = p.choices;
            q["description"] = p.description;
            params.push_back(std::move(q));
        }
        list.push_back({{"name", f.name},
                        {"description", f.description},
                        {"origin", f.origin},
                        {"params", std::move(params)}});
    }
    Json& warnings = j["warnings"] = Json::array();
    for (const auto& d : diagnostics)
        warnings.push_back({{"file", d.file}, {"filter", d.filter}, {"message", d.message}});
    std::printf("%s\n", j.dump(2).c_str());
}

}  // namespace

int runFilters(const std::vector<std::string>& argv) {
    const Args args(argv, {"plugin-path"}, {"json", "help"});
    if (args.flag("help")) {
        std::fputs(kFiltersUsage, stdout);
        return 0;
    }
    if (!args.positional().empty())
        throw ConfigError("unexpected argument '" + args.positional().front() + "'\n" +
                          kFiltersUsage);
    const auto registry = plugin::FilterRegistry::discover(args.values("plugin-path"));
    for (const auto& d : registry.diagnostics())
        std::fprintf(stderr, "rbpf filters: warning: %s\n", d.message.c_str());
    if (args.flag("json"))
        printJson(registry.list(), registry.diagnostics());
    else
        printText(registry.list());
    return 0;
}

}  // namespace rbpf::cli
