#include <rbpf/io/InputGuard.h>

#include <rbpf/core/Errors.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>

namespace rbpf::io {

namespace {

std::string num(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.6g", v);
    return buf;
}

bool finite(const Pose2& p) {
    return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.theta);
}

}  // namespace

InputGuard::InputGuard(std::string source, const SourceOptions& options)
    : source_(std::move(source)), limits_(options.limits), warn_(options.warn) {}

void InputGuard::report(std::size_t line, const std::string& message, const std::string& handling) {
    if (limits_.strict) throw IoError::at(source_, line, message + " (strict)");
    const std::string text = IoError::at(source_, line, message + ": " + handling).what();
    if (++warnings_ > kMaxWarnings + 1) return;
    const std::string shown =
        warnings_ > kMaxWarnings ? source_ + ": further input warnings are not shown" : text;
    if (warn_)
        warn_(shown);
    else
        std::fprintf(stderr, "warning: %s\n", shown.c_str());
}

void InputGuard::checkTime(std::optional<double>& last, double t, std::size_t line,
                           const char* what) {
    if (!std::isfinite(t))
        throw IoError::at(source_, line, std::string(what) + " timestamp is not finite");
    if (last && std::abs(t - *last) > limits_.max_time_gap)
        report(line,
               std::string(what) + " timestamps jump by " + num(t - *last) + " s (limit " +
                   num(limits_.max_time_gap) + " s)",
               "kept");
    last = t;
}

TimedPose InputGuard::odometry(const TimedPose& record, std::size_t line) {
    checkTime(last_odometry_t_, record.t, line, "odometry");
    if (!finite(record.pose)) throw IoError::at(source_, line, "odometry pose is not finite");
    Pose2 used = correction_ ? correction_->oplus(record.pose) : record.pose;
    if (last_raw_) {
        const double dt = record.t - last_raw_->t;
        const double credited = dt > 0.0 && dt <= limits_.max_time_gap
                                    ? std::max(dt, limits_.min_dt)
                                    : limits_.untimed_dt;
        const Pose2 step = record.pose.ominus(last_raw_->pose);
        const double dist = std::hypot(step.x, step.y), turn = std::abs(step.theta);
        if (dist > limits_.max_speed * credited || turn > limits_.max_turn_rate * credited) {
            report(line,
                   "implausible odometry step: " + num(dist) + " m and " + num(turn) + " rad in " +
                       num(dt) + " s (limits " + num(limits_.max_speed) + " m/s, " +
                       num(limits_.max_turn_rate) + " rad/s)",
                   "taken as no motion");
            // From here on a record's pose is used as seen from the previous pose used.
            correction_ = last_used_.oplus(record.pose.inverse());
            used = last_used_;
        }
    }
    last_raw_ = record;
    last_used_ = used;
    return {record.t, used};
}

void InputGuard::scan(Step& step, std::size_t line) {
    checkTime(last_scan_t_, step.timestamp, line, "scan");
    Scan& s = step.scan;
    const std::string& label = step.sensor_label;
    const auto [first, inserted] = beams_.emplace(label, s.size());
    if (!inserted && first->second != s.size())
        report(line,
               "scan of " + std::to_string(s.size()) + " beams; this sensor's first had " +
                   std::to_string(first->second),
               "used as it is");
    const float limit = static_cast<float>(limits_.max_range);
    if (!(s.max_range <= limit)) {
        if (inserted)
            report(line,
                   "sensor range " + num(s.max_range) + " m is beyond any sensor's (limit " +
                       num(limits_.max_range) + " m)",
                   "taken as " + num(limit) + " m");
        s.max_range = limit;
        s.max_usable_range = std::min(s.max_usable_range, limit);
    }
    std::size_t beyond = 0;
    float largest = 0.0f;
    for (std::size_t k = 0; k < s.size() && k < s.valid.size(); ++k)
        if (s.valid[k] && s.ranges[k] >= limit) {
            s.valid[k] = 0;
            ++beyond;
            largest = std::max(largest, s.ranges[k]);
        }
    if (beyond)
        report(line,
               std::to_string(beyond) + " beams beyond " + num(limit) + " m (up to " +
                   num(largest) + " m)",
               "flagged invalid");
    // A scan with no usable beam and ranges that are not numbers (a driver writing NaN for every
    // beam, say): nothing of it can be mapped, which a user should hear of. NaN among usable
    // beams is how some sensors say "no return", and stays quiet.
    // The beams are counted only for a scan with none usable (hasValidBeam stops at the first).
    if (!s.hasValidBeam()) {
        const auto not_finite = static_cast<std::size_t>(std::count_if(
            s.ranges.begin(), s.ranges.end(), [](float r) { return !std::isfinite(r); }));
        if (not_finite > 0)
            report(line,
                   "scan has no usable range (" + std::to_string(not_finite) + " of " +
                       std::to_string(s.size()) + " beams NaN or infinite)",
                   "only its odometry is used");
    }
    if (step.has_odometry) step.odometry = odometry({step.timestamp, step.odometry}, line).pose;
}

}  // namespace rbpf::io
