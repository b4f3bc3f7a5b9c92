#pragma once
// Configuration of KobukiDriver, with its YAML form (the `kobuki:` section of a live config).

#include <mrpt/containers/yaml.h>

#include <cstddef>
#include <string>

namespace rbpf::live {

struct KobukiDriverParams {
    std::string port = "/dev/kobuki";        ///< tty path (e.g. /dev/ttyUSB0, or a pty slave)
    bool use_gyro_heading = true;            ///< heading from the gyro instead of the encoders
    double lost_timeout_s = 0.5;             ///< no valid packet for this long: the link is lost
    double reconnect_period_s = 0.1;         ///< delay between reopen attempts
    double command_timeout_s = 0.0;          ///< > 0: stop if no command was set for this long
    std::size_t max_queued_samples = 10000;  ///< oldest odometry samples dropped beyond this
    double battery_capacity_v = 16.5;
    double battery_low_v = 14.0;
    double battery_dangerous_v = 13.2;

    /// Throws ConfigError naming the offending key ("<key_path>.lost_timeout_s", ...).
    void validate(const std::string& key_path = "kobuki") const;

    /// Defaults overridden by the keys of the mapping `node` (a null node gives the defaults),
    /// then validated. Unknown keys, non-scalar or unparsable values throw ConfigError naming
    /// "<key_path>.<key>".
    static KobukiDriverParams fromYaml(const mrpt::containers::yaml& node,
                                       const std::string& key_path = "kobuki");
    /// Every field, as a mapping that fromYaml() reads back.
    mrpt::containers::yaml toYaml() const;
};

}  // namespace rbpf::live
