#include "Args.h"

#include <rbpf/core/Errors.h>
#include <rbpf/core/NumberText.h>

#include <algorithm>

namespace rbpf::cli {

namespace {
bool contains(const std::vector<std::string>& v, const std::string& s) {
    return std::find(v.begin(), v.end(), s) != v.end();
}
}  // namespace

Args::Args(const std::vector<std::string>& argv, const std::vector<std::string>& value_options,
           const std::vector<std::string>& flag_options) {
    for (std::size_t i = 0; i < argv.size(); ++i) {
        const std::string& a = argv[i];
        if (a.size() < 3 || a.compare(0, 2, "--") != 0) {
            positional_.push_back(a);
            continue;
        }
        std::string name = a.substr(2);
        std::optional<std::string> inline_value;
        if (const auto eq = name.find('='); eq != std::string::npos) {
            inline_value = name.substr(eq + 1);
            name = name.substr(0, eq);
        }
        if (contains(flag_options, name)) {
            if (inline_value) throw ConfigError("option --" + name + " takes no value");
            flags_.push_back(name);
        } else if (contains(value_options, name)) {
            if (inline_value) {
                values_[name].push_back(*inline_value);
            } else {
                if (i + 1 >= argv.size()) throw ConfigError("option --" + name + " needs a value");
                values_[name].push_back(argv[++i]);
            }
        } else {
            throw ConfigError("unknown option --" + name);
        }
    }
}

bool Args::flag(const std::string& name) const { return contains(flags_, name); }

std::optional<std::string> Args::value(const std::string& name) const {
    const auto it = values_.find(name);
    if (it == values_.end() || it->second.empty()) return std::nullopt;
    return it->second.back();
}

std::vector<std::string> Args::values(const std::string& name) const {
    const auto it = values_.find(name);
    return it == values_.end() ? std::vector<std::string>{} : it->second;
}

std::optional<long long> Args::integer(const std::string& name) const {
    const auto v = value(name);
    if (!v) return std::nullopt;
    const auto n = parseInteger(*v);
    if (!n) throw ConfigError("option --" + name + ": '" + *v + "' is not an integer");
    return n;
}

std::optional<double> Args::real(const std::string& name) const {
    const auto v = value(name);
    if (!v) return std::nullopt;
    const auto x = parseFinite(*v);
    if (!x) throw ConfigError("option --" + name + ": '" + *v + "' is not a number");
    return x;
}

}  // namespace rbpf::cli
