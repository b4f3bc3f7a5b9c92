#pragma once

// What the session worker hands to the GUI thread, at most ~30 times a second: an immutable
// snapshot plus the per-step statistics the GUI has not seen yet.

#include <rbpf/filter/Engine.h>
#include <rbpf/filter/Snapshot.h>
#include <rbpf/filter/StepStats.h>
#include <rbpf/io/Step.h>

#include <QImage>
#include <QMetaType>

#include <cstddef>
#include <memory>
#include <vector>

namespace rbpf::gui {

struct Frame {
    std::shared_ptr<const filter::Snapshot> snapshot;
    /// The best particle's map as grey levels (rasterizeMap), north up, one pixel per cell,
    /// cropped to the known cells plus a margin; null when there is no map. Its georeference:
    /// x of column 0's left edge, y of row 0's top edge, metres per pixel.
    QImage map_image;
    double map_x_min = 0.0, map_y_max = 0.0, map_resolution = 0.05;
    /// Statistics of steps first_index .. first_index + new_stats.size() - 1; the GUI drops
    /// whatever it held from first_index on (a seek back truncates).
    std::size_t first_index = 0;
    std::vector<filter::StepStats> new_stats;
    std::shared_ptr<const io::Step> step;  ///< the last processed Step (its scan), or null
    std::size_t processed = 0;             ///< Steps processed so far
    bool at_end = false;
    bool playing = false;
    filter::MemoryStats memory;
    quint64 session = 0;  ///< SessionConfig::session of the run that made it
};

using FramePtr = std::shared_ptr<const Frame>;

}  // namespace rbpf::gui

Q_DECLARE_METATYPE(rbpf::gui::FramePtr)
