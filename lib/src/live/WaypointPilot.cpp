#include <rbpf/live/WaypointPilot.h>

#include <algorithm>
#include <chrono>
#include <cmath>

namespace rbpf::live {

WaypointPilot::WaypointPilot(KobukiDriver& driver, std::vector<sim::Waypoint> waypoints,
                             Pose2 start, WaypointPilotParams params)
    : driver_(driver), start_(start), params_(params) {
    // The robot stands on waypoint 0; each lap visits the rest and closes back on waypoint 0.
    if (waypoints.size() >= 2) {
        const auto& a = waypoints.front();
        const auto& b = waypoints.back();
        const bool closed = std::hypot(a.x - b.x, a.y - b.y) < 1e-6;
        for (int lap = 0; lap < std::max(1, params_.laps); ++lap) {
            route_.insert(route_.end(), waypoints.begin() + 1, waypoints.end());
            if (!closed) route_.push_back(a);
        }
    }
}

WaypointPilot::~WaypointPilot() { stop(); }

void WaypointPilot::start() {
    if (running_.exchange(true)) return;
    thread_ = std::thread([this] { run(); });
}

void WaypointPilot::stop() {
    if (!running_.exchange(false)) return;
    if (thread_.joinable()) thread_.join();
    driver_.stopMotion();
}

void WaypointPilot::run() {
    std::size_t target = 0;
    while (running_ && target < route_.size()) {
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
        const auto sample = driver_.latest();
        if (!sample) continue;
        const Pose2 p = start_.oplus(sample->pose);
        const double dx = route_[target].x - p.x, dy = route_[target].y - p.y;
        const double dist = std::hypot(dx, dy);
        if (dist < params_.reach_m) {
            ++target;
            ++reached_;
            continue;
        }
        const double err = wrapAngle(std::atan2(dy, dx) - p.theta);
        const double turn = params_.turn_rate;
        double v = 0.0, w = 0.0;
        if (std::fabs(err) > params_.heading_tolerance) {
            w = std::clamp(2.0 * err, -turn, turn);
            if (std::fabs(w) < 0.15) w = std::copysign(0.15, err);
        } else {
            v = std::min(params_.speed, 0.8 * dist + 0.05);
            w = std::clamp(1.5 * err, -turn, turn);
        }
        driver_.setVelocity(v, w);
    }
    driver_.stopMotion();
    finished_ = target >= route_.size();
}

}  // namespace rbpf::live
