#pragma once

#include <rbpf/mrpt/RawlogWriter.h>
#include <rbpf/sim/Lidar.h>
#include <rbpf/sim/Odometry.h>
#include <rbpf/sim/RobotPath.h>

#include <cstdint>
#include <string>
#include <vector>

namespace rbpf::sim {

/// Everything `rbpf sim` takes. Keys are the CLI option names without "--" ("range-noise");
/// a YAML config uses the same names (dashes or underscores), flat.
struct SimConfig {
    std::string world = "lab";  ///< preset name, image, map_server YAML or .gridmap file
    double resolution = 0.05;   ///< m per cell: procedural worlds and images
    double size_x = 0.0;        ///< procedural world size override (m); 0: the preset's
    double size_y = 0.0;
    std::uint64_t seed = 1;
    std::string waypoints;  ///< file of "x y" lines, or "x,y;x,y;..."; empty: explore
    PathParams path;
    LidarParams lidar;
    OdometryParams odometry;
    bool odometry_at_origin = false;  ///< odometry starts at (0,0,0) instead of the true pose
    io::RawlogLayout layout = io::RawlogLayout::Observations;

    /// Sets one key from text. Throws ConfigError naming `where` (e.g. "option --beams") for an
    /// unknown key or a malformed value; ranges are checked by validate().
    void set(const std::string& key, const std::string& value, const std::string& where);
    /// All noise and systematic errors to zero (lidar noise, dropouts, spurious returns,
    /// odometry noise, wheel and wheelbase errors).
    void makeExact();
    /// Reads a flat YAML mapping of keys. IoError for an unreadable file, ConfigError naming the
    /// file and key otherwise.
    void applyYamlFile(const std::string& path);
    /// Throws ConfigError naming the option of the first out-of-range value.
    void validate() const;
    /// The effective configuration as YAML (what sim.yaml records), keys in a fixed order.
    std::string toYaml() const;

    /// Keys that take a value, and keys that are flags on the command line.
    static std::vector<std::string> valueKeys();
    static std::vector<std::string> flagKeys();
};

}  // namespace rbpf::sim
