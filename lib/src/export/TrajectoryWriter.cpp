#include <rbpf/core/Errors.h>
#include <rbpf/export/TrajectoryWriter.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>

namespace rbpf::exporter {

namespace {

struct FileCloser {
    void operator()(std::FILE* f) const { std::fclose(f); }
};
using File = std::unique_ptr<std::FILE, FileCloser>;

File openForWriting(const std::string& path) {
    File f(std::fopen(path.c_str(), "w"));
    if (!f) throw IoError::at(path, 0, std::string("cannot write: ") + std::strerror(errno));
    return f;
}

void finish(File f, const std::string& path) {
    const bool bad = std::ferror(f.get()) != 0;
    if (std::fclose(f.release()) != 0 || bad) throw IoError::at(path, 0, "write failed");
}

}  // namespace

void writeTrajectory(const std::string& path, const std::vector<TimedPose>& poses) {
    File f = openForWriting(path);
    std::fputs("# timestamp x y theta\n", f.get());
    for (const TimedPose& p : poses)
        std::fprintf(f.get(), "%.6f %.6f %.6f %.6f\n", p.t, p.pose.x, p.pose.y, p.pose.theta);
    finish(std::move(f), path);
}

void writeTum(const std::string& path, const std::vector<TimedPose>& poses) {
    File f = openForWriting(path);
    std::fputs("# timestamp tx ty tz qx qy qz qw\n", f.get());
    for (const TimedPose& p : poses) {
        // A rotation by theta about +z: q = (0, 0, sin(theta/2), cos(theta/2)).
        const double h = 0.5 * p.pose.theta;
        std::fprintf(f.get(), "%.6f %.6f %.6f 0.000000 0.000000 0.000000 %.9f %.9f\n", p.t,
                     p.pose.x, p.pose.y, std::sin(h), std::cos(h));
    }
    finish(std::move(f), path);
}

}  // namespace rbpf::exporter
