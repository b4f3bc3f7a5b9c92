#include "Args.h"
#include "Commands.h"

#include <rbpf/core/Errors.h>
#include <rbpf/core/NumberText.h>
#include <rbpf/export/JsonWriter.h>
#include <rbpf/plugin/FilterRegistry.h>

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

void writeValue(exporter::JsonWriter& w, const ParamValue& v) {
    if (const auto* b = std::get_if<bool>(&v))
        w.value(*b);
    else if (const auto* i = std::get_if<std::int64_t>(&v))
        w.value(*i);
    else if (const auto* d = std::get_if<double>(&v))
        w.value(*d);
    else
        w.value(std::get<std::string>(v));
}

void printJson(const std::vector<plugin::FilterInfo>& filters,
               const std::vector<plugin::PluginDiagnostic>& diagnostics) {
    exporter::JsonWriter w(2);
    w.beginObject().key("filters").beginArray();
    for (const auto& f : filters) {
        w.beginObject();
        w.key("name").value(f.name);
        w.key("description").value(f.description);
        w.key("origin").value(f.origin);
        w.key("params").beginArray();
        for (const auto& p : f.params) {
            w.beginObject();
            w.key("name").value(p.name);
            w.key("type").value(typeName(p.type));
            w.key("default");
            writeValue(w, p.default_value);
            if (isNumeric(p.type)) {
                w.key("min");
                p.min <= -kUnbounded ? w.null() : w.value(p.min);
                w.key("max");
                p.max >= kUnbounded ? w.null() : w.value(p.max);
            }
            if (p.type == ParamSpec::Type::Enum) {
                w.key("choices").beginArray();
                for (const auto& c : p.choices) w.value(c);
                w.endArray();
            }
            w.key("description").value(p.description);
            w.endObject();
        }
        w.endArray().endObject();
    }
    w.endArray();
    w.key("warnings").beginArray();
    for (const auto& d : diagnostics) {
        w.beginObject();
        w.key("file").value(d.file);
        w.key("filter").value(d.filter);
        w.key("message").value(d.message);
        w.endObject();
    }
    w.endArray().endObject();
    std::printf("%s\n", w.str().c_str());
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
