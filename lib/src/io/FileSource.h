#pragma once

// What the file-backed sources report beyond the Source interface (for LogSummary).

#include <rbpf/io/LogFormat.h>
#include <rbpf/io/Source.h>

#include <cstddef>
#include <string>

namespace rbpf::io::detail {

class FileSource : public Source {
   public:
    /// The format as far as read (a rawlog's kind is known once its records are seen).
    virtual LogFormat format() const = 0;
    /// Raw odometry records read so far (ODOM lines, odometry observations, actions).
    virtual std::size_t odometryRecords() const = 0;
    /// Label of the sensor of the last Step returned.
    virtual std::string lastSensorLabel() const = 0;
};

}  // namespace rbpf::io::detail
