#include <rbpf/core/Errors.h>
#include <rbpf/core/YamlFile.h>

#include <mrpt/containers/yaml.h>

#include <fstream>
#include <sstream>

namespace rbpf {

mrpt::containers::yaml readYamlFile(const std::string& path, const std::string& what,
                                    bool is_data) {
    std::ifstream in(path);
    if (!in) throw IoError(path + ": cannot open " + what);
    std::stringstream text;
    text << in.rdbuf();
    try {
        return mrpt::containers::yaml::FromText(text.str());
    } catch (const std::exception& e) {
        const std::string message = path + ": not valid YAML: " + mrptMessage(e.what());
        if (is_data) throw IoError(message);
        throw ConfigError(message);
    }
}

}  // namespace rbpf
