#pragma once

#include <rbpf/io/Step.h>

#include <cstdio>
#include <string>
#include <vector>

namespace rbpf::sim {

/// Writes Steps as a CARMEN log (the datasets README's layout, readable by rbpf::io::openSource):
/// PARAM lines for the laser's maximum range and mount, then per step an ODOM line at the scan
/// time and an FLASER line (odometry pose in both pose fields). A scan whose beams are not
/// CARMEN's fixed 180-degree fan (rbpf::io::carmenBeamLayout) is written as ROBOTLASER1, which
/// carries its own start angle and spacing. Ranges in mm (%.4f m); invalid beams as the maximum
/// range. Lives in sim/ because only the simulator writes CARMEN so far. Not thread-safe.
class CarmenLogWriter {
   public:
    /// `comments`: lines written first, each prefixed "# ". Throws IoError naming `path`.
    CarmenLogWriter(const std::string& path, const std::vector<std::string>& comments = {});
    ~CarmenLogWriter();
    CarmenLogWriter(const CarmenLogWriter&) = delete;
    CarmenLogWriter& operator=(const CarmenLogWriter&) = delete;

    /// Appends one step (its scan; odometry when has_odometry). IoError naming the file.
    void write(const io::Step& step);
    /// Flushes and closes; IoError when the data could not be written. Also done (silently)
    /// by the destructor.
    void close();

   private:
    std::string path_;
    std::FILE* file_ = nullptr;
    bool wrote_params_ = false;
    bool ok_ = true;
};

}  // namespace rbpf::sim
