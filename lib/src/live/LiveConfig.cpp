#include <rbpf/core/ConfigValue.h>
#include <rbpf/core/Errors.h>
#include <rbpf/core/YamlFile.h>
#include <rbpf/live/LiveConfig.h>

#include <mrpt/containers/yaml.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

namespace rbpf::live {

namespace {

double number(const mrpt::containers::yaml& v, const std::string& key) {
    return config::toReal(config::scalar(v, key), key);
}

TeleopLimits teleopFromYaml(const mrpt::containers::yaml& node) {
    TeleopLimits t;
    config::forEachKey(
        node, "teleop",
        [&t](const std::string& key, const std::string& value, const std::string& where) {
            double* field = key == "max_linear"    ? &t.max_linear
                            : key == "max_angular" ? &t.max_angular
                            : key == "deadman_s"   ? &t.deadman_s
                                                   : nullptr;
            if (!field) config::unknownKey(where, {"max_linear", "max_angular", "deadman_s"});
            *field = config::toReal(value, where);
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
                map.applyYaml(v, key);  // the keys and checks of `rbpf map`
            else if (key == "kobuki")
                kobuki = KobukiDriverParams::fromYaml(v, "kobuki");
            else if (key == "lidar")
                lidar = LidarDeviceParams::fromYaml(v, "lidar");
            else if (key == "teleop")
                teleop = teleopFromYaml(v);
            else if (key == "simulation")
                simulation = SimulatedRobotParams::fromYaml(v, "simulation");
            else if (key == "simulated") {
                simulated = config::toBool(config::scalar(v, key), key);
            } else if (key == "duration_s") {
                duration_s = number(v, key);
                if (duration_s < 0) throw ConfigError(key + ": must be >= 0");
            } else if (key == "connect_timeout_s") {
                connect_timeout_s = number(v, key);
                if (!(connect_timeout_s > 0)) throw ConfigError(key + ": must be > 0");
            } else
                config::unknownKey(
                    key, {"filter", "source", "output", "kobuki", "lidar", "simulation", "teleop",
                          "simulated", "duration_s", "connect_timeout_s"});
        } catch (const ConfigError& e) {
            throw ConfigError(path + ": " + e.what());
        }
    }
}

}  // namespace rbpf::live
