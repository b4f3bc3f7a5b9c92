#include <rbpf/io/LogSummary.h>

#include "FileSource.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>
#include <sstream>

namespace rbpf::io {

struct SummarizingSource::Acc {
    struct Sensor {
        SensorSummary summary;
        std::set<std::size_t> counts;
        bool first = true;
    };
    LogSummary s;
    std::map<std::string, Sensor> sensors;
    std::vector<std::string> order;
    bool have_prev = false;
    Pose2 prev;

    void add(const Step& step, const std::string& label) {
        const Scan& scan = step.scan;
        if (s.scans == 0) s.first_time = step.timestamp;
        if (s.scans > 0 && step.timestamp == s.last_time) ++s.time_repeats;
        if (s.scans > 0 && step.timestamp < s.last_time) ++s.time_steps_back;
        s.last_time = step.timestamp;
        ++s.scans;
        auto [it, inserted] = sensors.try_emplace(label);
        if (inserted) order.push_back(label);
        Sensor& a = it->second;
        a.summary.label = label;
        ++a.summary.scans;
        a.counts.insert(scan.size());
        if (scan.size() > 0) {
            const double lo = scan.sensor_pose.theta + scan.angle(0);
            const double hi = scan.sensor_pose.theta + scan.angle(scan.size() - 1);
            const double ap = hi - lo;
            if (a.first || ap > a.summary.aperture) {
                a.summary.aperture = ap;
                a.summary.angle_min = lo;
                a.summary.angle_max = hi;
            }
            a.first = false;
        }
        a.summary.max_range = std::max(a.summary.max_range, static_cast<double>(scan.max_range));
        s.beams += scan.size();
        for (unsigned char v : scan.valid) s.invalid_beams += v ? 0 : 1;
        if (step.has_odometry) {
            if (have_prev)
                s.odometry_path_length +=
                    std::hypot(step.odometry.x - prev.x, step.odometry.y - prev.y);
            prev = step.odometry;
            have_prev = true;
        }
    }
};

SummarizingSource::SummarizingSource(std::unique_ptr<Source> source, std::string path)
    : source_(std::move(source)), acc_(std::make_unique<Acc>()) {
    acc_->s.path = std::move(path);
}

SummarizingSource::~SummarizingSource() = default;

std::optional<Step> SummarizingSource::next() {
    std::optional<Step> step = source_->next();
    if (step) {
        const auto* file = dynamic_cast<const detail::FileSource*>(source_.get());
        acc_->add(*step, file ? file->lastSensorLabel() : std::string());
    }
    return step;
}

LogSummary SummarizingSource::summary() const {
    LogSummary s = acc_->s;
    if (const auto* file = dynamic_cast<const detail::FileSource*>(source_.get())) {
        s.format = file->format();
        s.odometry_records = file->odometryRecords();
    }
    s.duration = s.last_time - s.first_time;
    s.scan_rate = s.scans > 1 && s.duration > 0 ? static_cast<double>(s.scans - 1) / s.duration : 0;
    s.invalid_fraction = s.beams ? static_cast<double>(s.invalid_beams) / s.beams : 0.0;
    for (const auto& label : acc_->order) {
        const Acc::Sensor& a = acc_->sensors.at(label);
        SensorSummary sensor = a.summary;
        sensor.beam_counts.assign(a.counts.begin(), a.counts.end());
        s.sensors.push_back(std::move(sensor));
    }
    return s;
}

LogSummary summarizeLog(const std::string& path, const SourceOptions& options) {
    SummarizingSource source(openSource(path, options), path);
    while (source.next()) {
    }
    return source.summary();
}

namespace {

std::string num(double v, int precision = 6) {
    char buf[64];
    std::snprintf(buf, sizeof(buf), "%.*g", precision, v);
    return buf;
}

std::string deg(double rad) { return num(rad * 180.0 / M_PI, 6); }

std::string jsonString(const std::string& s) {
    std::string out = "\"";
    for (unsigned char c : s) {
        if (c == '"' || c == '\\') {
            out += '\\';
            out += static_cast<char>(c);
        } else if (c < 0x20) {
            char buf[8];
            std::snprintf(buf, sizeof(buf), "\\u%04x", c);
            out += buf;
        } else {
            out += static_cast<char>(c);
        }
    }
    return out + "\"";
}

std::string counts(const std::vector<std::size_t>& v, const char* sep) {
    std::string out;
    for (std::size_t i = 0; i < v.size(); ++i) out += (i ? sep : "") + std::to_string(v[i]);
    return out;
}

std::string timeOrder(const LogSummary& s) {
    if (s.time_repeats + s.time_steps_back == 0) return "increasing";
    std::string t = std::to_string(s.time_repeats) + " scans repeat the previous scan's, " +
                    std::to_string(s.time_steps_back) + " step back";
    if (s.time_repeats > 0) t += " (scores pair such logs by scan order)";
    return t;
}

}  // namespace

std::string formatText(const LogSummary& s) {
    std::ostringstream o;
    o << "file:              " << s.path << "\n"
      << "format:            " << toString(s.format) << "\n"
      << "scans:             " << s.scans << "\n"
      << "odometry records:  " << s.odometry_records << "\n"
      << "duration:          " << num(s.duration) << " s (" << num(s.first_time, 16) << " .. "
      << num(s.last_time, 16) << ")\n"
      << "scan rate:         " << num(s.scan_rate, 4) << " Hz\n"
      << "timestamps:        " << timeOrder(s) << "\n"
      << "invalid beams:     " << num(100.0 * s.invalid_fraction, 4) << " % (" << s.invalid_beams
      << " of " << s.beams << ")\n"
      << "odometry path:     " << num(s.odometry_path_length) << " m\n";
    for (const auto& x : s.sensors) {
        o << "sensor " << (x.label.empty() ? std::string("(no label)") : "'" + x.label + "'")
          << ": " << x.scans << " scans, beams " << counts(x.beam_counts, "/") << ", aperture "
          << deg(x.aperture) << " deg (" << deg(x.angle_min) << " .. " << deg(x.angle_max)
          << " deg), max range " << num(x.max_range) << " m\n";
    }
    return o.str();
}

std::string formatJson(const LogSummary& s) {
    std::ostringstream o;
    o << "{\n  \"file\": " << jsonString(s.path)
      << ",\n  \"format\": " << jsonString(toString(s.format)) << ",\n  \"scans\": " << s.scans
      << ",\n  \"odometry_records\": " << s.odometry_records
      << ",\n  \"first_time\": " << num(s.first_time, 16)
      << ",\n  \"last_time\": " << num(s.last_time, 16)
      << ",\n  \"duration_s\": " << num(s.duration, 10)
      << ",\n  \"scan_rate_hz\": " << num(s.scan_rate, 10)
      << ",\n  \"time_repeats\": " << s.time_repeats
      << ",\n  \"time_steps_back\": " << s.time_steps_back << ",\n  \"beams\": " << s.beams
      << ",\n  \"invalid_beams\": " << s.invalid_beams
      << ",\n  \"invalid_fraction\": " << num(s.invalid_fraction, 10)
      << ",\n  \"odometry_path_length_m\": " << num(s.odometry_path_length, 10)
      << ",\n  \"sensors\": [";
    for (std::size_t i = 0; i < s.sensors.size(); ++i) {
        const auto& x = s.sensors[i];
        o << (i ? "," : "") << "\n    {\"label\": " << jsonString(x.label)
          << ", \"scans\": " << x.scans << ", \"beam_counts\": [" << counts(x.beam_counts, ", ")
          << "], \"aperture_deg\": " << deg(x.aperture)
          << ", \"angle_min_deg\": " << deg(x.angle_min)
          << ", \"angle_max_deg\": " << deg(x.angle_max)
          << ", \"max_range_m\": " << num(x.max_range) << "}";
    }
    o << (s.sensors.empty() ? "]\n}\n" : "\n  ]\n}\n");
    return o.str();
}

}  // namespace rbpf::io
