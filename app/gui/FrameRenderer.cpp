#include "FrameRenderer.h"

#include <rbpf/export/MapImage.h>

#include <mrpt/maps/COccupancyGridMap2D.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <limits>
#include <utility>

namespace rbpf::gui {

namespace {
using Cell = mrpt::maps::COccupancyGridMap2D::cellType;
constexpr int kCellMin = std::numeric_limits<Cell>::min();
constexpr int kCellMax = std::numeric_limits<Cell>::max();

/// rasterizeMap's classification of every raw cell value (the same float probability from
/// getCell(), the same default thresholds), reduced to ranges: p_occ falls as the raw
/// log-odds rise, so the unknown values form one interval [lo, hi], occupied lies below it
/// and free above. One compare per cell instead of a probability conversion.
struct Classifier {
    int lo = 0, hi = -1;  ///< raw values classified unknown
    std::uint8_t below = exporter::kGreyOccupied, above = exporter::kGreyFree;
    std::array<std::uint8_t, kCellMax - kCellMin + 1> lut{};  ///< grey by raw value - kCellMin
    bool intervals = true;  ///< lut[] has the three-range shape above (it always should)

    Classifier() {
        const exporter::MapImageParams params;
        lo = kCellMax + 1;
        hi = kCellMin - 1;
        for (int v = kCellMin; v <= kCellMax; ++v) {
            const double p_occ =
                1.0 -
                static_cast<double>(mrpt::maps::COccupancyGridMap2D::l2p(static_cast<Cell>(v)));
            std::uint8_t grey = exporter::kGreyUnknown;
            if (p_occ > params.occupied_thresh)
                grey = exporter::kGreyOccupied;
            else if (p_occ < params.free_thresh)
                grey = exporter::kGreyFree;
            lut[static_cast<std::size_t>(v - kCellMin)] = grey;
            if (grey == exporter::kGreyUnknown) {
                lo = std::min(lo, v);
                hi = std::max(hi, v);
            }
        }
        if (lo > kCellMin) below = lut[static_cast<std::size_t>(lo - 1 - kCellMin)];
        if (hi < kCellMax) above = lut[static_cast<std::size_t>(hi + 1 - kCellMin)];
        intervals = lo <= hi;
        for (int v = kCellMin; v <= kCellMax; ++v)
            intervals = intervals && lut[static_cast<std::size_t>(v - kCellMin)] == byRange(v);
    }
    std::uint8_t byRange(int v) const {
        return v < lo ? below : (v > hi ? above : exporter::kGreyUnknown);
    }
    std::uint8_t byTable(Cell v) const {
        return lut[static_cast<std::size_t>(static_cast<int>(v) - kCellMin)];
    }
    /// (v - lo) as unsigned exceeds the interval's width exactly when v is outside it.
    bool known(Cell v) const {
        if (!intervals) return byTable(v) != exporter::kGreyUnknown;
        return static_cast<unsigned>(static_cast<int>(v) - lo) > static_cast<unsigned>(hi - lo);
    }
    /// First known cell in row[from, to), or -1.
    int firstKnown(const Cell* row, int from, int to) const {
        for (int c = from; c < to; ++c)
            if (known(row[c])) return c;
        return -1;
    }
    /// Last known cell in row[from, to), or -1.
    int lastKnown(const Cell* row, int from, int to) const {
        for (int c = to - 1; c >= from; --c)
            if (known(row[c])) return c;
        return -1;
    }
    void toGrey(const Cell* src, std::uint8_t* dst, int n) const {
        if (!intervals) {
            for (int c = 0; c < n; ++c) dst[c] = byTable(src[c]);
            return;
        }
        // Written as selects so the compiler vectorises it.
        const std::uint8_t unknown = exporter::kGreyUnknown, b = below, a = above;
        for (int c = 0; c < n; ++c) {
            const int v = src[c];
            dst[c] = v < lo ? b : (v > hi ? a : unknown);
        }
    }
};

const Classifier& classifier() {
    static const Classifier instance;
    return instance;
}
}  // namespace

FrameRenderer::FrameRenderer(std::function<void(FramePtr)> deliver)
    : deliver_(std::move(deliver)), thread_([this] { loop(); }) {}

FrameRenderer::~FrameRenderer() {
    {
        std::lock_guard<std::mutex> lock(mutex_);
        stop_ = true;
        queue_.clear();
    }
    wake_.notify_all();
    thread_.join();
}

void FrameRenderer::submit(std::shared_ptr<Frame> frame) {
    {
        std::lock_guard<std::mutex> lock(mutex_);
        queue_.push_back(std::move(frame));
    }
    wake_.notify_one();
}

bool FrameRenderer::busy() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return working_ || !queue_.empty();
}

void FrameRenderer::render(Frame& frame) {
    if (!frame.snapshot || !frame.snapshot->map) return;
    const auto& grid = *frame.snapshot->map;
    const Classifier& k = classifier();
    const int w = static_cast<int>(grid.getSizeX()), h = static_cast<int>(grid.getSizeY());
    if (w <= 0 || h <= 0) {
        frame.map_image = QImage();
        return;
    }
    // A pre-allocated grid is mostly unknown: crop to the known cells plus a margin, so the
    // view fits and draws only what was mapped. The bounding box of the known cells (cell
    // rows cy, columns c) costs a full scan of the unknown border rows only; rows between
    // them are scanned just outside the box found so far.
    int c_min = w, c_max = -1, cy_min = -1, cy_max = -1;
    for (int cy = 0; cy < h && cy_min < 0; ++cy) {
        const Cell* row = grid.getRow(cy);
        const int first = k.firstKnown(row, 0, w);
        if (first < 0) continue;
        cy_min = cy;
        c_min = first;
        c_max = k.lastKnown(row, first, w);
    }
    if (cy_min < 0) {  // nothing known yet: the whole grid
        c_min = cy_min = 0;
        c_max = w - 1;
        cy_max = h - 1;
    } else {
        for (int cy = h - 1; cy > cy_min && cy_max < 0; --cy) {
            const Cell* row = grid.getRow(cy);
            const int first = k.firstKnown(row, 0, w);
            if (first < 0) continue;
            cy_max = cy;
            c_min = std::min(c_min, first);
            c_max = std::max(c_max, k.lastKnown(row, first, w));
        }
        if (cy_max < 0) cy_max = cy_min;
        for (int cy = cy_min + 1; cy < cy_max; ++cy) {
            const Cell* row = grid.getRow(cy);
            const int first = k.firstKnown(row, 0, c_min);
            if (first >= 0) c_min = first;
            const int last = k.lastKnown(row, c_max + 1, w);
            if (last >= 0) c_max = last;
        }
    }
    constexpr int kMargin = 10;
    const int col0 = std::max(0, c_min - kMargin), col1 = std::min(w - 1, c_max + kMargin);
    const int cy0 = std::max(0, cy_min - kMargin), cy1 = std::min(h - 1, cy_max + kMargin);
    // North up: image row 0 holds the top cell row, cy1.
    QImage image(col1 - col0 + 1, cy1 - cy0 + 1, QImage::Format_Grayscale8);
    const int iw = image.width(), ih = image.height();
    for (int r = 0; r < ih; ++r) k.toGrey(grid.getRow(cy1 - r) + col0, image.scanLine(r), iw);
    frame.map_image = std::move(image);
    frame.map_resolution = grid.getResolution();
    frame.map_x_min = grid.getXMin() + col0 * frame.map_resolution;
    frame.map_y_max = grid.getYMax() - (h - 1 - cy1) * frame.map_resolution;
}

void FrameRenderer::loop() {
    for (;;) {
        std::shared_ptr<Frame> frame;
        {
            std::unique_lock<std::mutex> lock(mutex_);
            wake_.wait(lock, [this] { return stop_ || !queue_.empty(); });
            if (stop_) return;
            frame = std::move(queue_.front());
            queue_.pop_front();
            working_ = true;
        }
        try {
            render(*frame);
        } catch (const std::exception&) {
            frame->map_image = QImage();  // a frame without a map image rather than none
        }
        deliver_(frame);
        std::lock_guard<std::mutex> lock(mutex_);
        working_ = false;
    }
}

}  // namespace rbpf::gui
