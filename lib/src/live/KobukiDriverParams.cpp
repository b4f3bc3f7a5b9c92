#include <rbpf/core/ConfigValue.h>
#include <rbpf/core/Errors.h>
#include <rbpf/live/KobukiDriverParams.h>

namespace rbpf::live {
namespace {
using config::forEachKey;
using config::toBool;
using config::toInteger;
using config::toReal;

}  // namespace

void KobukiDriverParams::validate(const std::string& key_path) const {
    const std::string k = key_path + ".";
    auto positive = [&k](double v, const char* key) {
        if (!(v > 0)) throw ConfigError(k + key + ": must be > 0");
    };
    if (port.empty()) throw ConfigError(k + "port: empty device path");
    positive(lost_timeout_s, "lost_timeout_s");
    positive(reconnect_period_s, "reconnect_period_s");
    if (!(command_timeout_s >= 0)) throw ConfigError(k + "command_timeout_s: must be >= 0");
    if (max_queued_samples == 0) throw ConfigError(k + "max_queued_samples: must be > 0");
    if (!(battery_dangerous_v < battery_low_v && battery_low_v < battery_capacity_v))
        throw ConfigError(k + "battery_*_v: need battery_dangerous_v < battery_low_v < " +
                          "battery_capacity_v");
}

KobukiDriverParams KobukiDriverParams::fromYaml(const mrpt::containers::yaml& node,
                                                const std::string& key_path) {
    KobukiDriverParams p;
    forEachKey(node, key_path,
               [&p](const std::string& key, const std::string& v, const std::string& where) {
                   if (key == "port")
                       p.port = v;
                   else if (key == "use_gyro_heading")
                       p.use_gyro_heading = toBool(v, where);
                   else if (key == "lost_timeout_s")
                       p.lost_timeout_s = toReal(v, where);
                   else if (key == "reconnect_period_s")
                       p.reconnect_period_s = toReal(v, where);
                   else if (key == "command_timeout_s")
                       p.command_timeout_s = toReal(v, where);
                   else if (key == "max_queued_samples")
                       p.max_queued_samples =
                           static_cast<std::size_t>(toInteger(v, where, 1, 10000000));
                   else if (key == "battery_capacity_v")
                       p.battery_capacity_v = toReal(v, where);
                   else if (key == "battery_low_v")
                       p.battery_low_v = toReal(v, where);
                   else if (key == "battery_dangerous_v")
                       p.battery_dangerous_v = toReal(v, where);
                   else
                       throw ConfigError(where + ": unknown key");
               });
    p.validate(key_path);
    return p;
}

mrpt::containers::yaml KobukiDriverParams::toYaml() const {
    mrpt::containers::yaml y;
    y["port"] = port;
    y["use_gyro_heading"] = use_gyro_heading;
    y["lost_timeout_s"] = lost_timeout_s;
    y["reconnect_period_s"] = reconnect_period_s;
    y["command_timeout_s"] = command_timeout_s;
    y["max_queued_samples"] = static_cast<uint64_t>(max_queued_samples);
    y["battery_capacity_v"] = battery_capacity_v;
    y["battery_low_v"] = battery_low_v;
    y["battery_dangerous_v"] = battery_dangerous_v;
    return y;
}

}  // namespace rbpf::live
