#pragma once

#include <string>

namespace mrpt::containers {
class yaml;
}

namespace rbpf {

/// Reads and parses the YAML file `path`; `what` names it in messages ("config file", "bench
/// spec", ...). Throws IoError "<path>: cannot open <what>" when it cannot be read, and, when
/// it is not valid YAML, ConfigError (or IoError when `is_data`, for files a program wrote)
/// naming the file.
mrpt::containers::yaml readYamlFile(const std::string& path, const std::string& what,
                                    bool is_data = false);

/// Parses YAML `text` as readYamlFile does a file's; `name` stands for the file in messages.
mrpt::containers::yaml parseYamlText(const std::string& text, const std::string& name,
                                     bool is_data = false);

}  // namespace rbpf
