#include <rbpf/core/ConfigValue.h>
#include <rbpf/core/Errors.h>
#include <rbpf/core/YamlFile.h>
#include <rbpf/run/MapConfig.h>

#include <mrpt/containers/yaml.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace rbpf::run {

namespace {

/// The field of `limits` that key "source.<name>" sets.
double& limitsField(io::InputLimits& limits, const std::string& key) {
    if (key == "source.max_speed") return limits.max_speed;
    if (key == "source.max_turn_rate") return limits.max_turn_rate;
    if (key == "source.max_time_gap") return limits.max_time_gap;
    return limits.max_range;
}

/// Sets one scalar key path. `where` prefixes messages (a file name, or "--set").
void setKey(MapConfig& c, const std::string& key, const std::string& value) {
    static const std::string kParams = "filter.params.";
    if (!config::isUtf8(value)) throw ConfigError(key + ": is not UTF-8 text");
    if (key == "filter.name" || key == "filter") {
        if (value.empty()) throw ConfigError(key + ": is empty");
        c.filter = value;
    } else if (key == "filter.particles" || key == "particles") {
        c.particles = static_cast<std::size_t>(config::toInteger(value, key, 1));
    } else if (key == "filter.seed" || key == "seed") {
        c.seed = static_cast<std::uint64_t>(config::toInteger(value, key, 0));
    } else if (key.compare(0, kParams.size(), kParams) == 0) {
        c.params.push_back({key.substr(kParams.size()), value, key});
    } else if (key == "source.min_range") {
        c.source.min_range = config::toReal(value, key);
    } else if (key == "source.max_speed" || key == "source.max_turn_rate" ||
               key == "source.max_time_gap" || key == "source.max_range") {
        const double v = config::toReal(value, key);
        if (!(v > 0.0)) throw ConfigError(key + ": must be > 0");
        limitsField(c.source.limits, key) = v;
    } else if (key == "source.strict") {
        c.source.limits.strict = config::toBool(value, key);
    } else if (key == "output.octomap") {
        c.write_octomap = config::toBool(value, key);
    } else if (key == "output.reference") {
        c.reference = value;
    } else if (key == "output.octomap_height") {
        c.octomap_height = config::toReal(value, key);
        if (!(c.octomap_height > 0)) throw ConfigError(key + ": must be > 0");
    } else {
        config::unknownKey(
            key, {"filter.name", "filter.particles", "filter.seed", "filter.params.<name>",
                  "source.min_range", "source.max_speed", "source.max_turn_rate",
                  "source.max_time_gap", "source.max_range", "source.strict", "output.octomap",
                  "output.octomap_height", "output.reference"});
    }
}

void applyNode(MapConfig& c, const mrpt::containers::yaml& node, const std::string& key) {
    if (node.isMap()) {
        for (const auto& kv : node.asMap())
            applyNode(c, kv.second, (key.empty() ? "" : key + ".") + kv.first.as<std::string>());
    } else if (node.isScalar()) {
        setKey(c, key, node.as<std::string>());
    } else if (node.isNullNode()) {
        throw ConfigError(key + ": has no value");
    } else {
        throw ConfigError(key + ": must be a scalar or a mapping");
    }
}

void applyDocument(MapConfig& config, const mrpt::containers::yaml& doc, const std::string& name) {
    if (doc.isNullNode() || (doc.isMap() && doc.asMap().empty())) return;
    if (!doc.isMap()) throw ConfigError(name + ": the top level must be a mapping");
    try {
        applyNode(config, doc, "");
    } catch (const ConfigError& e) {
        throw ConfigError(name + ": " + e.what());
    }
}

}  // namespace

void MapConfig::applyYamlFile(const std::string& path) {
    applyDocument(*this, readYamlFile(path, "config file"), path);
}

void MapConfig::applyYamlText(const std::string& text, const std::string& name) {
    applyDocument(*this, parseYamlText(text, name), name);
}

void MapConfig::applyYaml(const mrpt::containers::yaml& section, const std::string& key) {
    applyNode(*this, section, key);
}

void MapConfig::applySet(const std::string& assignment) {
    auto [key, value] = splitAssignment(assignment);
    if (key.find('.') == std::string::npos && key != "filter" && key != "particles" &&
        key != "seed")
        key = "filter.params." + key;
    try {
        setKey(*this, key, value);
    } catch (const ConfigError& e) {
        throw ConfigError(std::string("--set: ") + e.what());
    }
}

ParamSet MapConfig::resolveParams(const std::vector<ParamSpec>& specs) const {
    ParamSet set(specs);
    for (const auto& p : params) set.setFromText(p.name, p.text, p.key_path);
    return set;
}

std::string MapConfig::toYaml(const ParamSet& resolved) const {
    std::ostringstream o;
    o.precision(10);
    o << "filter:\n"
      << "  name: " << config::yamlScalar(filter) << "\n"
      << "  particles: " << particles << "\n"
      << "  seed: " << seed << "\n"
      << "  params:\n";
    for (const auto& [name, value] : resolved.values())
        o << "    " << config::yamlScalar(name) << ": " << config::yamlScalar(toText(value))
          << "\n";
    o << "source:\n"
      << "  min_range: " << source.min_range << "\n"
      << "  max_speed: " << source.limits.max_speed << "\n"
      << "  max_turn_rate: " << source.limits.max_turn_rate << "\n"
      << "  max_time_gap: " << source.limits.max_time_gap << "\n"
      << "  max_range: " << source.limits.max_range << "\n"
      << "  strict: " << (source.limits.strict ? "true" : "false") << "\n"
      << "output:\n"
      << "  octomap: " << (write_octomap ? "true" : "false") << "\n"
      << "  octomap_height: " << octomap_height << "\n";
    if (!reference.empty()) o << "  reference: " << config::yamlScalar(reference) << "\n";
    return o.str();
}

}  // namespace rbpf::run
