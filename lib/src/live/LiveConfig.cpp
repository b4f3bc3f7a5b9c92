#include <rbpf/core/Errors.h>
#include <rbpf/core/YamlFile.h>
#include <rbpf/live/LiveConfig.h>

#include "ConfigValues.h"

#include <cstdlib>
#include <fstream>
#include <sstream>

namespace rbpf::live {

namespace {

// The map sections go through MapConfig::applySet leaf by leaf, so their keys and checks stay
// exactly those of `rbpf map`.
void applyMapSection(run::MapConfig& c, const mrpt::containers::yaml& node,
                     const std::string& prefix) {
    if (node.isMap()) {
        for (const auto& kv : node.asMap())
            applyMapSection(c, kv.second, prefix + "." + kv.first.as<std::string>());
        return;
    }
    if (!node.isScalar()) throw ConfigError("key '" + prefix + "' must be a scalar or a mapping");
    try {
        c.applySet(prefix + "=" + node.as<std::string>());
    } catch (const ConfigError& e) {
        std::string what = e.what();
        const std::string set = "--set: ";
        if (what.rfind(set, 0) == 0) what.erase(0, set.size());
        throw ConfigError(what);
    }
}

double number(const mrpt::containers::yaml& v, const std::string& key) {
    if (!v.isScalar()) throw ConfigError("key '" + key + "' must be a number");
    return detail::toDouble(v.as<std::string>(), "key '" + key + "'");
}

TeleopLimits teleopFromYaml(const mrpt::containers::yaml& node) {
    TeleopLimits t;
    detail::forEachKey(
        node, "teleop",
        [&t](const std::string& key, const std::string& value, const std::string& where) {
            double* field = key == "max_linear"    ? &t.max_linear
                            : key == "max_angular" ? &t.max_angular
                            : key == "deadman_s"   ? &t.deadman_s
                                                   : nullptr;
            if (!field)
                throw ConfigError(where +
                                  ": unknown key (known: max_linear, max_angular, "
                                  "deadman_s)");
            *field = detail::toDouble(value, where);
            if (!(*field > 0)) throw ConfigError(where + ": must be > 0");
        });
    return t;
}

}  // namespace

void LiveConfig::applyYamlFile(const std::string& path) {
    const mrpt::containers::yaml doc = readYamlFile(path, "config file");
    if (doc.isNullNode() || (doc.isMap() && doc.asMap().empty())) return;
    if (!doc.isMap()) throw ConfigError(path + ": the top level must be a mapping");
    for (const auto& kv : doc.asMap()) {
        const std::string key = kv.first.as<std::string>();
        const auto& v = kv.second;
        try {
            if (key == "filter" || key == "source" || key == "output")
                applyMapSection(map, v, key);
            else if (key == "kobuki")
                kobuki = KobukiDriverParams::fromYaml(v, "kobuki");
            else if (key == "lidar")
                lidar = LidarDeviceParams::fromYaml(v, "lidar");
            else if (key == "teleop")
                teleop = teleopFromYaml(v);
            else if (key == "simulation")
                simulation = SimulatedRobotParams::fromYaml(v, "simulation");
            else if (key == "simulated") {
                if (!v.isScalar()) throw ConfigError("key 'simulated' must be a boolean");
                simulated = detail::toBool(v.as<std::string>(), "key 'simulated'");
            } else if (key == "duration_s") {
                duration_s = number(v, key);
                if (duration_s < 0) throw ConfigError("key 'duration_s': must be >= 0");
            } else if (key == "connect_timeout_s") {
                connect_timeout_s = number(v, key);
                if (!(connect_timeout_s > 0))
                    throw ConfigError("key 'connect_timeout_s': must be > 0");
            } else
                throw ConfigError("key '" + key +
                                  "': unknown (known: filter, source, output, kobuki, lidar, "
                                  "simulation, teleop, simulated, duration_s, "
                                  "connect_timeout_s)");
        } catch (const ConfigError& e) {
            throw ConfigError(path + ": " + e.what());
        }
    }
}

}  // namespace rbpf::live
