#include <rbpf/core/Errors.h>
#include <rbpf/core/NumberText.h>
#include <rbpf/core/Params.h>

#include <algorithm>
#include <sstream>

namespace rbpf {

namespace {

std::string describeRange(const ParamSpec& s) {
    std::ostringstream o;
    o << "[" << s.min << ", " << s.max << "]";
    return o.str();
}

}  // namespace

ParamSpec ParamSpec::real(const std::string& name, double def, double lo, double hi,
                          const std::string& description) {
    ParamSpec s;
    s.name = name;
    s.type = Type::Double;
    s.default_value = def;
    s.min = lo;
    s.max = hi;
    s.description = description;
    return s;
}

ParamSpec ParamSpec::integer(const std::string& name, std::int64_t def, double lo, double hi,
                             const std::string& description) {
    ParamSpec s = real(name, 0.0, lo, hi, description);
    s.type = Type::Int;
    s.default_value = def;
    return s;
}

ParamSpec ParamSpec::flag(const std::string& name, bool def, const std::string& description) {
    ParamSpec s;
    s.name = name;
    s.type = Type::Bool;
    s.default_value = def;
    s.description = description;
    return s;
}

ParamSpec ParamSpec::text(const std::string& name, const std::string& def,
                          const std::string& description) {
    ParamSpec s;
    s.name = name;
    s.type = Type::String;
    s.default_value = def;
    s.description = description;
    return s;
}

ParamSpec ParamSpec::choice(const std::string& name, const std::string& def,
                            std::vector<std::string> choices, const std::string& description) {
    ParamSpec s;
    s.name = name;
    s.type = Type::Enum;
    s.default_value = def;
    s.choices = std::move(choices);
    s.description = description;
    return s;
}

std::pair<std::string, std::string> splitAssignment(const std::string& assignment) {
    const auto eq = assignment.find('=');
    if (eq == std::string::npos || eq == 0)
        throw ConfigError("--set '" + assignment + "': expected key=value");
    return {assignment.substr(0, eq), assignment.substr(eq + 1)};
}

std::string toText(const ParamValue& v) {
    struct Visitor {
        std::string operator()(bool b) const { return b ? "true" : "false"; }
        std::string operator()(std::int64_t i) const { return std::to_string(i); }
        std::string operator()(double d) const { return formatExact(d); }
        std::string operator()(const std::string& s) const { return s; }
    };
    return std::visit(Visitor{}, v);
}

ParamSet::ParamSet(const std::vector<ParamSpec>& specs) : specs_(specs) {
    for (const auto& s : specs_) values_[s.name] = s.default_value;
}

const ParamSpec& ParamSet::spec(const std::string& name, const std::string& key_path) const {
    for (const auto& s : specs_)
        if (s.name == name) return s;
    std::string known;
    for (const auto& s : specs_) known += (known.empty() ? "" : ", ") + s.name;
    throw ConfigError("unknown parameter '" + key_path + "' (known: " + known + ")");
}

void ParamSet::setFromText(const std::string& name, const std::string& text,
                           const std::string& key_path) {
    const ParamSpec& s = spec(name, key_path);
    const auto bad = [&](const std::string& why) {
        return ConfigError("parameter '" + key_path + "': '" + text + "' " + why);
    };
    switch (s.type) {
        case ParamSpec::Type::Bool: {
            const auto b = parseBoolean(text);
            if (!b) throw bad("is not a boolean (true/false)");
            values_[name] = *b;
            return;
        }
        case ParamSpec::Type::Int: {
            const auto parsed = parseInteger(text);
            if (!parsed) throw bad("is not an integer");
            const long long v = *parsed;
            if (v < s.min || v > s.max) throw bad("is outside " + describeRange(s));
            values_[name] = static_cast<std::int64_t>(v);
            return;
        }
        case ParamSpec::Type::Double: {
            const auto parsed = parseFinite(text);
            if (!parsed) throw bad("is not a number");
            const double v = *parsed;
            if (v < s.min || v > s.max) throw bad("is outside " + describeRange(s));
            values_[name] = v;
            return;
        }
        case ParamSpec::Type::String:
            values_[name] = text;
            return;
        case ParamSpec::Type::Enum: {
            if (std::find(s.choices.begin(), s.choices.end(), text) == s.choices.end()) {
                std::string c;
                for (const auto& x : s.choices) c += (c.empty() ? "" : ", ") + x;
                throw bad("is not one of: " + c);
            }
            values_[name] = text;
            return;
        }
    }
}

namespace {
template <typename T>
const T& getAs(const std::map<std::string, ParamValue>& values, const std::string& name,
               const char* type) {
    const auto it = values.find(name);
    if (it == values.end()) throw ConfigError("parameter '" + name + "' is not declared");
    if (const T* p = std::get_if<T>(&it->second)) return *p;
    throw ConfigError("parameter '" + name + "' is not of type " + type);
}
}  // namespace

bool ParamSet::getBool(const std::string& name) const { return getAs<bool>(values_, name, "bool"); }

std::int64_t ParamSet::getInt(const std::string& name) const {
    return getAs<std::int64_t>(values_, name, "int");
}

double ParamSet::getDouble(const std::string& name) const {
    const auto it = values_.find(name);
    if (it != values_.end())
        if (const auto* i = std::get_if<std::int64_t>(&it->second)) return static_cast<double>(*i);
    return getAs<double>(values_, name, "double");
}

const std::string& ParamSet::getString(const std::string& name) const {
    return getAs<std::string>(values_, name, "string");
}

}  // namespace rbpf
