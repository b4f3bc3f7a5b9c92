#include "CarmenSource.h"

#include <rbpf/core/Errors.h>
#include <rbpf/core/NumberText.h>
#include <rbpf/io/CarmenLayout.h>
#include <rbpf/io/MrptObjectBytes.h>
#include <rbpf/io/ScanNormalization.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <iterator>
#include <sstream>

namespace rbpf::io::detail {

namespace {

void split(const std::string& line, std::vector<std::string>& tok) {
    tok.clear();
    std::size_t i = 0;
    const std::size_t n = line.size();
    while (i < n) {
        while (i < n && std::isspace(static_cast<unsigned char>(line[i]))) ++i;
        const std::size_t s = i;
        while (i < n && !std::isspace(static_cast<unsigned char>(line[i]))) ++i;
        if (i > s) tok.emplace_back(line, s, i - s);
    }
}

bool isLaser(const std::string& t) { return t == "FLASER" || t == "RLASER" || t == "ROBOTLASER1"; }

/// A CARMEN message name (carmen/logger's, as far as logs of laser robots hold them).
bool isCarmenMessage(const std::string& t) {
    static const char* const kNames[] = {
        "PARAM",     "SYNC",        "ODOM",        "TRUEPOS",      "FLASER",    "RLASER",
        "LASER3",    "LASER4",      "RAWLASER1",   "RAWLASER2",    "RAWLASER3", "RAWLASER4",
        "RAWLASER5", "ROBOTLASER1", "ROBOTLASER2", "SONAR",        "BUMPER",    "GPSNMEA",
        "NMEAGGA",   "NMEARMC",     "IMU",         "BASEVELOCITY", "ARM",       "VECTORMOVE"};
    return std::any_of(std::begin(kNames), std::end(kNames), [&](const char* n) { return t == n; });
}

}  // namespace

CarmenSource::CarmenSource(const std::string& path, const SourceOptions& options)
    : path_(path), options_(options), in_(path), interp_(InputGuard(path, options)) {
    // First pass: the message names, for progress and the odometry policy.
    std::string line;
    std::vector<std::string> tok;
    bool odom_times_increase = true;
    double last_odom_t = 0.0;
    bool any_message = false;
    // A file cut short (or corrupt) part-way is read up to there: the second pass meets the same
    // error after the scans before it, and the reader's caller decides (run::Session keeps them).
    const auto readLine = [&]() {
        try {
            return in_.readLine(line);
        } catch (const IoError&) {
            if (!any_message) throw;  // nothing readable at all: an error at once
            return false;
        }
    };
    while (readLine()) {
        // The whitespace split() skips (isspace in the C locale), so both passes see one type.
        static const char* const kSpace = " \t\n\v\f\r";
        std::size_t s = line.find_first_not_of(kSpace);
        if (s == std::string::npos || line[s] == '#') continue;
        const std::size_t e = line.find_first_of(kSpace, s);
        const std::string type = line.substr(s, e == std::string::npos ? e : e - s);
        any_message = any_message || isCarmenMessage(type);
        if (isLaser(type)) ++total_scans_;
        if (type == "ODOM") {
            // Interpolating ODOM at scan times needs its timestamps to increase: intel's step
            // back 4 times, freiburg-campus stamps every line 0, infinite-corridor nearly every
            // line 4294970000.
            split(line, tok);
            const auto t = tok.size() > 7 ? parseReal(tok[7]) : std::nullopt;
            if (t) {  // a bad field is reported, with its line, when the log is read
                if (has_odom_lines_ && !(*t > last_odom_t)) odom_times_increase = false;
                last_odom_t = *t;
            }
            has_odom_lines_ = true;
        }
    }
    // Text that is taken for CARMEN by its content (LogFormat) but holds not one CARMEN message.
    if (!any_message)
        throw IoError::at(path_, 0, "unknown log format: neither CARMEN text nor an MRPT rawlog");
    // Otherwise each laser line's own odometry fields (CARMEN's odometry at that scan) are used.
    has_odom_lines_ = has_odom_lines_ && odom_times_increase;
    in_.rewind();
}

double CarmenSource::number(const std::vector<std::string>& tok, std::size_t i) const {
    const std::string& s = tok[i];
    const auto v = parseReal(s);
    if (!v)
        throw IoError::at(path_, line_no_,
                          tok[0] + ": field " + std::to_string(i) + " '" + s + "' is not a number");
    return *v;  // NaN/inf text parses; ranges flag it, poses reject it below
}

void CarmenSource::need(const std::vector<std::string>& tok, std::size_t n) const {
    if (tok.size() < n)
        throw IoError::at(path_, line_no_,
                          tok[0] + " has " + std::to_string(tok.size()) +
                              " fields, needs at least " + std::to_string(n));
}

void CarmenSource::pushScan(const std::string& label, Scan scan, const Pose2& odometry) {
    flagBeams(scan, options_);
    Step step;
    if (!has_odom_lines_) {
        step.has_odometry = true;  // the laser line's own, not looked up by time
        step.odometry = odometry;
        ++odometry_records_;
    }
    step.timestamp = scan.timestamp;
    step.sensor_label = label;
    step.observation = std::make_shared<const ObjectBytes>(scanObjectBytes(scan, label));
    step.scan = std::move(scan);
    interp_.addScan(std::move(step), line_no_);
    ++scans_read_;
}

void CarmenSource::parseLine(const std::vector<std::string>& tok) {
    const std::string& type = tok[0];
    const auto pose = [&](std::size_t i) {
        const Pose2 p{number(tok, i), number(tok, i + 1), number(tok, i + 2)};
        if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.theta))
            throw IoError::at(path_, line_no_, type + ": pose is not finite");
        return p;
    };
    const auto count = [&](std::size_t i) {
        const double v = number(tok, i);
        if (!(v >= 0.0 && v <= 1e6) || v != std::floor(v))
            throw IoError::at(path_, line_no_, type + ": '" + tok[i] + "' is not a beam count");
        return static_cast<std::size_t>(v);
    };
    if (type == "PARAM") {
        need(tok, 3);
        const std::string& key = tok[1];
        // Only the parameters that shape scans; others are unrelated robot settings.
        double* target = nullptr;
        if (key == "robot_front_laser_max") target = &front_.max_range;
        if (key == "robot_rear_laser_max") target = &rear_.max_range;
        if (key == "robot_frontlaser_offset") target = &front_.offset.x;
        if (key == "robot_rearlaser_offset") target = &rear_.offset.x;
        if (key == "robot_frontlaser_side_offset") target = &front_.offset.y;
        if (key == "robot_rearlaser_side_offset") target = &rear_.offset.y;
        if (key == "robot_frontlaser_angular_offset") target = &front_.offset.theta;
        if (key == "robot_rearlaser_angular_offset") target = &rear_.offset.theta;
        if (target) *target = number(tok, 2);
        return;
    }
    if (type == "ODOM") {
        // ODOM x y theta tv rv accel ipc_ts host logger_ts
        need(tok, 10);
        const TimedPose rec{number(tok, 7), pose(1)};
        if (!std::isfinite(rec.t))
            throw IoError::at(path_, line_no_, "ODOM: timestamp is not finite");
        if (!has_odom_lines_) return;  // timestamps that repeat: laser lines' odometry instead
        interp_.addOdometry(rec, line_no_);
        ++odometry_records_;
        return;
    }
    if (type == "FLASER" || type == "RLASER") {
        // NAME n r1..rn x y theta odom_x odom_y odom_theta ipc_ts host logger_ts
        need(tok, 2);
        const std::size_t n = count(1);
        need(tok, n + 11);
        const bool front = type == "FLASER";
        const Laser& laser = front ? front_ : rear_;
        Scan scan;
        const BeamLayout layout = carmenBeamLayout(n);
        scan.angle_min = static_cast<float>(layout.angle_min);
        scan.angle_increment = static_cast<float>(layout.angle_increment);
        scan.max_range =
            static_cast<float>(laser.max_range > 0 ? laser.max_range : kCarmenDefaultMaxRange);
        scan.sensor_pose = laser.offset;
        if (!front) scan.sensor_pose.theta = wrapAngle(M_PI + laser.offset.theta);
        scan.ranges.resize(n);
        for (std::size_t k = 0; k < n; ++k) scan.ranges[k] = static_cast<float>(number(tok, 2 + k));
        scan.timestamp = number(tok, n + 8);
        pushScan(type, std::move(scan), pose(n + 5));
        return;
    }
    if (type == "ROBOTLASER1") {
        // ROBOTLASER1 type start fov res max_range accuracy remission_mode n r1..rn m e1..em
        //   laser_x laser_y laser_theta robot_x robot_y robot_theta tv rv fwd side turn
        //   ipc_ts host logger_ts
        need(tok, 9);
        const std::size_t n = count(8);
        need(tok, 9 + n + 1);
        const std::size_t m = count(9 + n);
        const std::size_t base = 10 + n + m;
        need(tok, base + 14);
        Scan scan;
        const double start = number(tok, 2), fov = number(tok, 3), res = number(tok, 4);
        // A fan's angles lie within a turn either way (a corrupt 1e300 would make them infinite).
        constexpr double kTurn = 2.0 * M_PI;
        if (!(std::abs(start) <= kTurn && std::abs(fov) <= kTurn && std::abs(res) <= kTurn))
            throw IoError::at(path_, line_no_,
                              "ROBOTLASER1: start angle, field of view or resolution beyond a "
                              "full turn");
        scan.angle_min = static_cast<float>(start);
        scan.angle_increment =
            static_cast<float>(res > 0.0 ? res : (n > 1 ? fov / static_cast<double>(n - 1) : 1.0));
        const double max_range = number(tok, 5);
        scan.max_range = static_cast<float>(max_range > 0 ? max_range : kCarmenDefaultMaxRange);
        scan.ranges.resize(n);
        for (std::size_t k = 0; k < n; ++k) scan.ranges[k] = static_cast<float>(number(tok, 9 + k));
        const Pose2 laser_pose = pose(base);
        const Pose2 robot_pose = pose(base + 3);
        scan.sensor_pose = laser_pose.ominus(robot_pose);
        scan.timestamp = number(tok, base + 11);
        pushScan(type, std::move(scan), robot_pose);
        return;
    }
    // Other message types (SONAR, TRUEPOS, NMEA, ...) carry nothing for mapping.
}

bool CarmenSource::readRecord() {
    std::string line;
    std::vector<std::string> tok;
    while (in_.readLine(line)) {
        ++line_no_;
        split(line, tok);
        if (tok.empty() || tok[0][0] == '#') continue;
        const std::size_t before = scans_read_;
        parseLine(tok);
        if (scans_read_ != before || tok[0] == "ODOM") return true;
    }
    return false;
}

std::optional<Step> CarmenSource::next() {
    auto step = interp_.next([this] { return readRecord(); });
    if (!step) {
        if (returned_ == 0) throw IoError::at(path_, 0, "no laser scans in this CARMEN log");
        return std::nullopt;
    }
    ++returned_;
    last_label_ = step->sensor_label;
    return step;
}

double CarmenSource::progress() const {
    if (total_scans_ == 0) return 1.0;
    return static_cast<double>(returned_) / static_cast<double>(total_scans_);
}

}  // namespace rbpf::io::detail
