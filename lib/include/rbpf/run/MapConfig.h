#pragma once

#include <rbpf/core/Params.h>
#include <rbpf/io/Source.h>

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace mrpt::containers {
class yaml;
}

namespace rbpf::run {

/// The filter `rbpf map`, `rbpf live` and the GUI run when none is named: the paper's filter.
inline constexpr char kDefaultFilter[] = "annealed-ga";

/// Everything `rbpf map` runs from: defaults <- YAML file <- command-line flags <- --set.
/// Filter parameters are kept as text until the filter's specs are known (resolveParams).
struct MapConfig {
    std::string filter = kDefaultFilter;
    std::size_t particles = 30;
    std::uint64_t seed = 1;
    io::SourceOptions source;
    bool write_octomap = true;    ///< also write map.bt
    double octomap_height = 1.0;  ///< metres of wall extrusion in map.bt
    /// A reference trajectory (`t x y theta` lines) drawn in map-figure.png, aligned to the
    /// estimate as `rbpf eval` aligns it; empty: none.
    std::string reference;
    /// Filter parameters as given: (name, text, key path it came from).
    struct ParamText {
        std::string name, text, key_path;
    };
    std::vector<ParamText> params;

    /// Applies a YAML file (keys: filter.{name,particles,seed,params.*}, source.*, output.*).
    /// Throws ConfigError "<file>: <key path>: <what>" for unknown keys or bad values (the one
    /// format of every config, core/ConfigValue.h), IoError when the file cannot be read.
    void applyYamlFile(const std::string& path);
    /// Applies YAML `text` as applyYamlFile does a file's, `name` standing for the file.
    void applyYamlText(const std::string& text, const std::string& name);
    /// Applies one section of a YAML document, as applyYamlFile does, `key` its key path
    /// ("filter", "source", "output"): a live config's map sections. ConfigError names the key
    /// path, not the file.
    void applyYaml(const mrpt::containers::yaml& section, const std::string& key);
    /// Applies one `key=value` (key paths as in YAML; a bare name means filter.params.<name>).
    void applySet(const std::string& assignment);

    /// The filter parameters: the specs' defaults overridden by `params`, validated.
    ParamSet resolveParams(const std::vector<ParamSpec>& specs) const;

    /// The effective configuration as YAML (with the resolved parameters), for --print-config
    /// and report.json.
    std::string toYaml(const ParamSet& resolved) const;
};

}  // namespace rbpf::run
