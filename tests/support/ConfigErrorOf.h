#pragma once

// The message of the ConfigError that a configuration section's Params::fromYaml throws on YAML
// text, or "" when it takes the text: for tests of what the errors name.

#include <rbpf/core/Errors.h>

#include <mrpt/containers/yaml.h>

#include <string>

namespace rbpf::test {

template <class Params>
std::string configErrorOf(const std::string& yaml_text, const std::string& key_path) {
    try {
        Params::fromYaml(mrpt::containers::yaml::FromText(yaml_text), key_path);
    } catch (const ConfigError& e) {
        return e.what();
    }
    return "";
}

}  // namespace rbpf::test
