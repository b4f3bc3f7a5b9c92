#include <rbpf/core/Errors.h>
#include <rbpf/core/Params.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>

namespace rbpf {

namespace {

std::string describeRange(const ParamSpec& s) {
    std::ostringstream o;
    o << "[" << s.min << ", " << s.max << "]";
    return o.str();
}

std::string lower(std::string s) {
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
    return s;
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

std::string toText(const ParamValue& v) {
    struct Visitor {
        std::string operator()(bool b) const { return b ? "true" : "false"; }
        std::string operator()(std::int64_t i) const { return std::to_string(i); }
        std::string operator()(double d) const {
            std::ostringstream o;
            o.precision(10);
            o << d;
            return o.str();
        }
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
            const std::string t = lower(text);
            if (t == "true" || t == "1" || t == "yes" || t == "on")
                values_[name] = true;
            else if (t == "false" || t == "0" || t == "no" || t == "off")
                values_[name] = false;
            else
                throw bad("is not a boolean (true/false)");
            return;
        }
        case ParamSpec::Type::Int: {
            char* end = nullptr;
            errno = 0;
            const long long v = std::strtoll(text.c_str(), &end, 10);
            if (text.empty() || *end != '\0' || errno == ERANGE) throw bad("is not an integer");
            if (v < s.min || v > s.max) throw bad("is outside " + describeRange(s));
            values_[name] = static_cast<std::int64_t>(v);
            return;
        }
        case ParamSpec::Type::Double: {
            char* end = nullptr;
            const double v = std::strtod(text.c_str(), &end);
            if (text.empty() || *end != '\0' || !std::isfinite(v)) throw bad("is not a number");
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
