#include <rbpf/sim/CarmenLogWriter.h>

#include <rbpf/core/Errors.h>
#include <rbpf/io/CarmenLayout.h>

#include <cmath>

namespace rbpf::sim {

CarmenLogWriter::CarmenLogWriter(const std::string& path, const std::vector<std::string>& comments)
    : path_(path), file_(std::fopen(path.c_str(), "w")) {
    if (!file_) throw IoError::at(path, 0, "cannot write CARMEN log");
    for (const auto& c : comments) ok_ = ok_ && std::fprintf(file_, "# %s\n", c.c_str()) > 0;
}

CarmenLogWriter::~CarmenLogWriter() {
    if (file_) std::fclose(file_);
}

void CarmenLogWriter::write(const io::Step& step) {
    if (!file_) throw IoError::at(path_, 0, "write after close");
    const io::Scan& s = step.scan;
    const Pose2 odo = step.has_odometry ? step.odometry : Pose2{};
    const double ts = step.timestamp;
    const io::BeamLayout carmen = io::carmenBeamLayout(s.size());
    const bool fixed_fan = std::abs(carmen.angle_min - s.angle_min) < 1e-6 &&
                           std::abs(carmen.angle_increment - s.angle_increment) < 1e-6;
    if (!wrote_params_) {
        // The reader takes the laser's range limit and mount from PARAM lines (FLASER only).
        ok_ = ok_ &&
              std::fprintf(file_,
                           "PARAM robot_front_laser_max %.4f nohost 0\n"
                           "PARAM robot_frontlaser_offset %.6f nohost 0\n"
                           "PARAM robot_frontlaser_side_offset %.6f nohost 0\n"
                           "PARAM robot_frontlaser_angular_offset %.6f nohost 0\n",
                           s.max_range, s.sensor_pose.x, s.sensor_pose.y, s.sensor_pose.theta) > 0;
        wrote_params_ = true;
    }
    if (step.has_odometry)
        ok_ = ok_ && std::fprintf(file_, "ODOM %.6f %.6f %.6f 0 0 0 %.6f nohost %.6f\n", odo.x,
                                  odo.y, odo.theta, ts, ts) > 0;
    const auto ranges = [&] {
        for (std::size_t k = 0; k < s.size(); ++k) {
            const double r = s.valid[k] && std::isfinite(s.ranges[k]) ? s.ranges[k] : s.max_range;
            ok_ = ok_ && std::fprintf(file_, " %.4f", r) > 0;
        }
    };
    if (fixed_fan) {
        ok_ = ok_ && std::fprintf(file_, "FLASER %zu", s.size()) > 0;
        ranges();
        ok_ = ok_ && std::fprintf(file_, " %.6f %.6f %.6f %.6f %.6f %.6f %.6f nohost %.6f\n", odo.x,
                                  odo.y, odo.theta, odo.x, odo.y, odo.theta, ts, ts) > 0;
    } else {
        const double fov = s.angle_increment * static_cast<double>(s.size() - 1);
        ok_ =
            ok_ && std::fprintf(file_, "ROBOTLASER1 0 %.9f %.9f %.9f %.4f 0.01 0 %zu",
                                static_cast<double>(s.angle_min), fov,
                                static_cast<double>(s.angle_increment), s.max_range, s.size()) > 0;
        ranges();
        const Pose2 laser = odo.oplus(s.sensor_pose);
        ok_ = ok_ &&
              std::fprintf(file_, " 0 %.6f %.6f %.6f %.6f %.6f %.6f 0 0 0 0 0 %.6f nohost %.6f\n",
                           laser.x, laser.y, laser.theta, odo.x, odo.y, odo.theta, ts, ts) > 0;
    }
    if (!ok_) throw IoError::at(path_, 0, "cannot write CARMEN log");
}

void CarmenLogWriter::close() {
    if (!file_) return;
    const bool closed = std::fclose(file_) == 0;
    file_ = nullptr;
    if (!closed || !ok_) throw IoError::at(path_, 0, "cannot write CARMEN log");
}

}  // namespace rbpf::sim
