#include <rbpf/core/ConfigValue.h>
#include <rbpf/core/Errors.h>
#include <rbpf/live/SimulatedRobot.h>
#include <rbpf/sim/Lidar.h>
#include <rbpf/sim/WorldGenerator.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <random>

#include <unistd.h>

namespace rbpf::live {

namespace {
using config::forEachKey;
using config::toInteger;
using config::toReal;

}  // namespace

void SimulatedRobotParams::validate(const std::string& key_path) const {
    const std::string k = key_path + ".";
    sim::worldPreset(world, k + "world");
    if (laps < 1) throw ConfigError(k + "laps: must be at least 1");
    if (!(speed > 0 && speed <= 0.7)) throw ConfigError(k + "speed: must be in (0, 0.7] m/s");
    if (!(turn_rate > 0 && turn_rate <= 3.0))
        throw ConfigError(k + "turn_rate: must be in (0, 3] rad/s");
    if (!(range_noise >= 0 && range_noise < 0.5))
        throw ConfigError(k + "range_noise: must be in [0, 0.5) m");
    if (!(link_batch_s >= 0 && link_batch_s <= 1.0))
        throw ConfigError(k + "link_batch_s: must be in [0, 1] s");
}

SimulatedRobotParams SimulatedRobotParams::fromYaml(const mrpt::containers::yaml& node,
                                                    const std::string& key_path) {
    SimulatedRobotParams p;
    forEachKey(node, key_path,
               [&p](const std::string& key, const std::string& v, const std::string& where) {
                   constexpr long long kMaxSeed = std::numeric_limits<long long>::max();
                   if (key == "world")
                       p.world = v;
                   else if (key == "world_seed")
                       p.world_seed = static_cast<std::uint64_t>(toInteger(v, where, 0, kMaxSeed));
                   else if (key == "waypoints")
                       p.waypoints = sim::parseWaypointList(v, where);
                   else if (key == "laps")
                       p.laps = static_cast<int>(toInteger(v, where, 1, 1000000));
                   else if (key == "speed")
                       p.speed = toReal(v, where);
                   else if (key == "turn_rate")
                       p.turn_rate = toReal(v, where);
                   else if (key == "range_noise")
                       p.range_noise = toReal(v, where);
                   else if (key == "noise_seed")
                       p.noise_seed = static_cast<std::uint64_t>(toInteger(v, where, 0, kMaxSeed));
                   else if (key == "lidar_port")
                       p.lidar_port = static_cast<std::uint16_t>(toInteger(v, where, 0, 65535));
                   else if (key == "lidar_x")
                       p.lidar_mount.x = toReal(v, where);
                   else if (key == "lidar_y")
                       p.lidar_mount.y = toReal(v, where);
                   else if (key == "lidar_yaw_deg")
                       p.lidar_mount.theta = toReal(v, where) * M_PI / 180.0;
                   else if (key == "kobuki_link")
                       p.kobuki_link = v;
                   else if (key == "link_batch_s")
                       p.link_batch_s = toReal(v, where);
                   else
                       throw ConfigError(where + ": unknown key");
               });
    p.validate(key_path);
    return p;
}

SimulatedRobot::SimulatedRobot(SimulatedRobotParams params) : params_(std::move(params)) {
    params_.validate();
    world_ =
        sim::generateWorld(sim::worldPreset(params_.world, "simulation.world"), params_.world_seed);
    waypoints_ = params_.waypoints;
    if (waypoints_.empty()) waypoints_ = sim::exploreWaypoints(world_, sim::PathParams{});
    // The base is round and stops at walls: the whole disc must fit along the tour.
    sim::checkWaypoints(world_, waypoints_, "simulation.waypoints", kobuki::kBaseRadius);
    start_ = {waypoints_[0].x, waypoints_[0].y,
              std::atan2(waypoints_[1].y - waypoints_[0].y, waypoints_[1].x - waypoints_[0].x)};
}

SimulatedRobot::~SimulatedRobot() {
    stop();
    if (!link_dir_.empty()) {
        std::error_code ec;
        std::filesystem::remove_all(link_dir_, ec);
    }
}

void SimulatedRobot::start() {
    if (kobuki_) return;
    SimulatedKobukiOptions ko;
    ko.link_path = params_.kobuki_link;
    ko.batch_s = params_.link_batch_s;
    ko.collides = [this](const Pose2& p) {
        return sim::discHitsWall(world_, p.x, p.y, kobuki::kBaseRadius);
    };
    if (ko.link_path.empty()) {
        char tmpl[] = "/tmp/rbpf-live-sim-XXXXXX";
        if (!::mkdtemp(tmpl)) throw IoError("simulated robot: cannot create a temp directory");
        link_dir_ = tmpl;
        ko.link_path = link_dir_ + "/kobuki";
    }
    kobuki_ = std::make_unique<SimulatedKobuki>(ko);
    kobuki_->withBase([this](kobuki::SimulatedBase& b) { b.setPose(start_); });

    ScipSimulatorOptions so;
    so.port = params_.lidar_port;
    so.batch_s = params_.link_batch_s;
    const double max_range = so.model.dmax_mm / 1000.0;
    auto rng = std::make_shared<std::mt19937_64>(params_.noise_seed);
    so.ranges = [this, rng, max_range](const std::vector<double>& angles,
                                       std::vector<double>& ranges) {
        const Pose2 sensor = kobuki_->truePose().oplus(params_.lidar_mount);
        std::normal_distribution<double> noise(0.0, params_.range_noise);
        for (std::size_t i = 0; i < angles.size(); ++i) {
            const double r =
                sim::castRay(world_, sensor.x, sensor.y, sensor.theta + angles[i], max_range);
            ranges[i] = r >= max_range ? 0.0 : r + (params_.range_noise > 0 ? noise(*rng) : 0.0);
        }
    };
    lidar_ = std::make_unique<ScipSimulator>(std::move(so));
    lidar_->start();
    kobuki_->start();
}

void SimulatedRobot::stop() {
    if (lidar_) lidar_->stop();
    if (kobuki_) kobuki_->stop();
}

Pose2 SimulatedRobot::truePose() const { return kobuki_ ? kobuki_->truePose() : start_; }

std::string SimulatedRobot::kobukiPort() const { return kobuki_ ? kobuki_->devicePath() : ""; }

std::string SimulatedRobot::lidarAddress() const {
    return lidar_ ? "127.0.0.1:" + std::to_string(lidar_->port()) : "";
}

}  // namespace rbpf::live
