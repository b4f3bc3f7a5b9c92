#include <rbpf/sim/SimConfig.h>

#include <rbpf/core/ConfigValue.h>
#include <rbpf/core/Errors.h>
#include <rbpf/core/YamlFile.h>

#include <mrpt/containers/yaml.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

namespace rbpf::sim {

namespace {

constexpr double kDeg = M_PI / 180.0;

}  // namespace

std::vector<std::string> SimConfig::valueKeys() {
    return {"world",
            "resolution",
            "world-size",
            "seed",
            "waypoints",
            "laps",
            "speed",
            "turn-rate",
            "rate",
            "clearance",
            "explore-spacing",
            "start-time",
            "beams",
            "fov",
            "max-range",
            "min-range",
            "range-noise",
            "dropout",
            "spurious",
            "wheelbase",
            "wheel-radius-error",
            "wheel-radius-error-left",
            "wheel-radius-error-right",
            "wheelbase-error",
            "srr",
            "srt",
            "str",
            "stt",
            "gyro-noise",
            "odom-start",
            "format"};
}

std::vector<std::string> SimConfig::flagKeys() { return {"gyro", "exact"}; }

void SimConfig::set(const std::string& key_in, const std::string& v, const std::string& where) {
    std::string key = key_in;
    std::replace(key.begin(), key.end(), '_', '-');
    if (key == "world") {
        if (v.empty()) throw ConfigError(where + ": is empty");
        world = v;
    } else if (key == "resolution") {
        resolution = config::toReal(v, where);
    } else if (key == "world-size") {
        const auto x = v.find_first_of("x,");
        if (x == std::string::npos) throw ConfigError(where + ": '" + v + "' is not WIDTHxHEIGHT");
        size_x = config::toReal(v.substr(0, x), where);
        size_y = config::toReal(v.substr(x + 1), where);
        if (!(size_x > 0 && size_y > 0)) throw ConfigError(where + ": sizes must be > 0");
    } else if (key == "seed") {
        const long long s = config::toInteger(v, where);
        if (s < 0) throw ConfigError(where + ": must be >= 0");
        seed = static_cast<std::uint64_t>(s);
    } else if (key == "waypoints") {
        waypoints = v;
    } else if (key == "laps") {
        path.laps =
            static_cast<int>(std::clamp<long long>(config::toInteger(v, where), -1, 1000000));
    } else if (key == "speed") {
        path.speed = config::toReal(v, where);
    } else if (key == "turn-rate") {
        path.turn_rate = config::toReal(v, where) * kDeg;
    } else if (key == "rate") {
        path.rate = config::toReal(v, where);
    } else if (key == "clearance") {
        path.clearance = config::toReal(v, where);
    } else if (key == "explore-spacing") {
        path.explore_spacing = config::toReal(v, where);
    } else if (key == "start-time") {
        path.start_time = config::toReal(v, where);
    } else if (key == "beams") {
        lidar.beams =
            static_cast<int>(std::clamp<long long>(config::toInteger(v, where), -1, 1000000));
    } else if (key == "fov") {
        lidar.fov = config::toReal(v, where) * kDeg;
    } else if (key == "max-range") {
        lidar.max_range = config::toReal(v, where);
    } else if (key == "min-range") {
        lidar.min_range = config::toReal(v, where);
    } else if (key == "range-noise") {
        lidar.range_noise = config::toReal(v, where);
    } else if (key == "dropout") {
        lidar.dropout = config::toReal(v, where);
    } else if (key == "spurious") {
        lidar.spurious = config::toReal(v, where);
    } else if (key == "wheelbase") {
        odometry.wheelbase = config::toReal(v, where);
    } else if (key == "wheel-radius-error") {
        odometry.wheel_radius_error_left = odometry.wheel_radius_error_right =
            config::toReal(v, where);
    } else if (key == "wheel-radius-error-left") {
        odometry.wheel_radius_error_left = config::toReal(v, where);
    } else if (key == "wheel-radius-error-right") {
        odometry.wheel_radius_error_right = config::toReal(v, where);
    } else if (key == "wheelbase-error") {
        odometry.wheelbase_error = config::toReal(v, where);
    } else if (key == "srr") {
        odometry.srr = config::toReal(v, where);
    } else if (key == "srt") {
        odometry.srt = config::toReal(v, where);
    } else if (key == "str") {
        odometry.str = config::toReal(v, where);
    } else if (key == "stt") {
        odometry.stt = config::toReal(v, where);
    } else if (key == "gyro") {
        odometry.gyro = config::toBool(v, where);
    } else if (key == "gyro-noise") {
        odometry.gyro_noise = config::toReal(v, where);
    } else if (key == "exact") {
        if (config::toBool(v, where)) makeExact();
    } else if (key == "odom-start") {
        odometry_at_origin = config::toChoice(v, where, {"world", "origin"}) == "origin";
    } else if (key == "format") {
        layout = config::toChoice(v, where, {"obs", "sf"}) == "obs"
                     ? io::RawlogLayout::Observations
                     : io::RawlogLayout::SensoryFrames;
    } else {
        std::vector<std::string> known = valueKeys();
        for (const auto& k : flagKeys()) known.push_back(k);
        config::unknownKey(where, known);
    }
}

void SimConfig::makeExact() {
    lidar.range_noise = lidar.dropout = lidar.spurious = 0.0;
    odometry.srr = odometry.srt = odometry.str = odometry.stt = 0.0;
    odometry.wheel_radius_error_left = odometry.wheel_radius_error_right = 0.0;
    odometry.wheelbase_error = 0.0;
    odometry.gyro_noise = 0.0;
}

void SimConfig::applyYamlFile(const std::string& file) {
    const mrpt::containers::yaml doc = readYamlFile(file, "sim config");
    if (doc.isNullNode()) return;
    if (!doc.isMap()) throw ConfigError(file + ": the top level must be a mapping of keys");
    // "exact" first, so explicit noise values in the same file win over it.
    if (doc.has("exact"))
        set("exact", config::scalar(doc["exact"], file + ": exact"), file + ": exact");
    for (const auto& kv : doc.asMap()) {
        const std::string key = kv.first.as<std::string>();
        const std::string where = file + ": " + key;
        if (key == "exact") continue;
        if (key == "waypoints" && kv.second.isSequence()) {
            // [[x, y], ...] -> the list form
            std::string list;
            for (const auto& item : kv.second.asSequence()) {
                if (!item.isSequence() || item.asSequence().size() != 2)
                    throw ConfigError(where + ": each waypoint must be [x, y]");
                list += (list.empty() ? "" : ";") + item.asSequence()[0].as<std::string>() + "," +
                        item.asSequence()[1].as<std::string>();
            }
            set(key, list, where);
            continue;
        }
        set(key, config::scalar(kv.second, where), where);
    }
}

void SimConfig::validate() const {
    if (!(resolution >= 0.005 && resolution <= 1.0))
        throw ConfigError("option --resolution: must be in [0.005, 1] m");
    sim::validate(path);
    sim::validate(lidar);
    sim::validate(odometry);
}

std::string SimConfig::toYaml() const {
    std::ostringstream o;
    o.precision(10);
    o << "world: " << world << "\n"
      << "resolution: " << resolution << "\n";
    if (size_x > 0) o << "world-size: " << size_x << "x" << size_y << "\n";
    o << "seed: " << seed << "\n";
    if (!waypoints.empty()) o << "waypoints: \"" << waypoints << "\"\n";
    o << "laps: " << path.laps << "\n"
      << "speed: " << path.speed << "\n"
      << "turn-rate: " << path.turn_rate / kDeg << "\n"
      << "rate: " << path.rate << "\n"
      << "clearance: " << path.clearance << "\n"
      << "explore-spacing: " << path.explore_spacing << "\n"
      << "start-time: " << path.start_time << "\n"
      << "beams: " << lidar.beams << "\n"
      << "fov: " << lidar.fov / kDeg << "\n"
      << "max-range: " << lidar.max_range << "\n"
      << "min-range: " << lidar.min_range << "\n"
      << "range-noise: " << lidar.range_noise << "\n"
      << "dropout: " << lidar.dropout << "\n"
      << "spurious: " << lidar.spurious << "\n"
      << "wheelbase: " << odometry.wheelbase << "\n"
      << "wheel-radius-error-left: " << odometry.wheel_radius_error_left << "\n"
      << "wheel-radius-error-right: " << odometry.wheel_radius_error_right << "\n"
      << "wheelbase-error: " << odometry.wheelbase_error << "\n"
      << "srr: " << odometry.srr << "\n"
      << "srt: " << odometry.srt << "\n"
      << "str: " << odometry.str << "\n"
      << "stt: " << odometry.stt << "\n"
      << "gyro: " << (odometry.gyro ? "true" : "false") << "\n"
      << "gyro-noise: " << odometry.gyro_noise << "\n"
      << "odom-start: " << (odometry_at_origin ? "origin" : "world") << "\n"
      << "format: " << (layout == io::RawlogLayout::Observations ? "obs" : "sf") << "\n";
    return o.str();
}

}  // namespace rbpf::sim
