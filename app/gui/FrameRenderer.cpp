#include "FrameRenderer.h"

#include <rbpf/export/MapImage.h>

#include <rbpf/map/GridCells.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <limits>
#include <utility>

namespace rbpf::gui {

namespace {
using Cell = map::GridCells::Cell;
constexpr int kCellMin = std::numeric_limits<Cell>::min();
constexpr int kCellMax = std::numeric_limits<Cell>::max();

/// rasterizeMap's classification of every raw cell value (exporter::CellGreys' at the default
/// thresholds), reduced to ranges: p_occ falls as the raw log-odds rise, so the unknown values
/// form one interval [lo, hi], occupied lies below it and free above. One compare per cell
/// instead of a probability conversion.
struct Classifier {
    int lo = 0, hi = -1;  ///< raw values classified unknown
    std::uint8_t below = exporter::kGreyOccupied, above = exporter::kGreyFree;
    std::array<std::uint8_t, kCellMax - kCellMin + 1> lut{};  ///< grey by raw value - kCellMin
    bool intervals = true;  ///< lut[] has the three-range shape above (it always should)

    Classifier() {
        const exporter::CellGreys greys;  // the default thresholds, as the map files have them
        lo = kCellMax + 1;
        hi = kCellMin - 1;
        for (int v = kCellMin; v <= kCellMax; ++v) {
            const std::uint8_t grey = greys.grey(static_cast<Cell>(v));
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

/// The grey level of every raw TiledGrid cell: through MRPT's cell value, as render() sees it.
const std::array<std::uint8_t, 65536>& rawGrey() {
    static const auto lut = [] {
        std::array<std::uint8_t, 65536> t{};
        const Classifier& k = classifier();
        for (int r = -32768; r <= 32767; ++r)
            t[static_cast<std::size_t>(r + 32768)] = k.byTable(
                static_cast<Cell>(map::TiledGrid::cellValue(static_cast<std::int16_t>(r))));
        return t;
    }();
    return lut;
}

constexpr int kTile = map::TiledGrid::kTileSize;
constexpr int kCropMargin = 10;  ///< cells of unknown kept around the known ones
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
    if (!frame.snapshot) return;
    const auto map = filter::mapOf(*frame.snapshot);
    if (!map) return;
    const auto& grid = *map;
    const Classifier& k = classifier();
    const int w = static_cast<int>(grid.size_x), h = static_cast<int>(grid.size_y);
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
        const Cell* row = grid.row(static_cast<std::uint32_t>(cy));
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
            const Cell* row = grid.row(static_cast<std::uint32_t>(cy));
            const int first = k.firstKnown(row, 0, w);
            if (first < 0) continue;
            cy_max = cy;
            c_min = std::min(c_min, first);
            c_max = std::max(c_max, k.lastKnown(row, first, w));
        }
        if (cy_max < 0) cy_max = cy_min;
        for (int cy = cy_min + 1; cy < cy_max; ++cy) {
            const Cell* row = grid.row(static_cast<std::uint32_t>(cy));
            const int first = k.firstKnown(row, 0, c_min);
            if (first >= 0) c_min = first;
            const int last = k.lastKnown(row, c_max + 1, w);
            if (last >= 0) c_max = last;
        }
    }
    constexpr int kMargin = kCropMargin;
    const int col0 = std::max(0, c_min - kMargin), col1 = std::min(w - 1, c_max + kMargin);
    const int cy0 = std::max(0, cy_min - kMargin), cy1 = std::min(h - 1, cy_max + kMargin);
    // North up: image row 0 holds the top cell row, cy1.
    QImage image(col1 - col0 + 1, cy1 - cy0 + 1, QImage::Format_Grayscale8);
    const int iw = image.width(), ih = image.height();
    for (int r = 0; r < ih; ++r)
        k.toGrey(grid.row(static_cast<std::uint32_t>(cy1 - r)) + col0, image.scanLine(r), iw);
    frame.map_image = std::move(image);
    frame.map_resolution = grid.resolution;
    frame.map_x_min = grid.x_min + col0 * frame.map_resolution;
    frame.map_y_max = grid.y_max - (h - 1 - cy1) * frame.map_resolution;
}

void FrameRenderer::cover(const map::TiledGrid::Layout& layout, double resolution) {
    Canvas& c = canvas_;
    const bool inside = c.resolution == resolution && layout.tx0 >= c.tx0 && layout.ty0 >= c.ty0 &&
                        layout.tx0 + layout.ntx <= c.tx0 + c.ntx &&
                        layout.ty0 + layout.nty <= c.ty0 + c.nty;
    if (inside) return;
    // Grow with 8 tiles of slack on every side, so a map growing tile by tile does not copy
    // the canvas at every frame; what was drawn moves over.
    constexpr int kSlack = 8;
    Canvas grown;
    grown.resolution = resolution;
    // Kept only while the union stays near the map's own size: a log mapped far from the one
    // before (or another resolution) starts a fresh canvas, so its size follows the map's.
    const auto area = [](long long w, long long h) { return (w + 2 * kSlack) * (h + 2 * kSlack); };
    const long long union_w =
        std::max<long long>(layout.tx0 + layout.ntx, c.tx0 + c.ntx) - std::min(layout.tx0, c.tx0);
    const long long union_h =
        std::max<long long>(layout.ty0 + layout.nty, c.ty0 + c.nty) - std::min(layout.ty0, c.ty0);
    const bool keep = c.resolution == resolution && c.ntx > 0 &&
                      area(union_w, union_h) <= 4 * area(layout.ntx, layout.nty);
    int tx0 = layout.tx0, ty0 = layout.ty0;
    int tx1 = layout.tx0 + layout.ntx, ty1 = layout.ty0 + layout.nty;
    if (keep) {
        tx0 = std::min(tx0, c.tx0);
        ty0 = std::min(ty0, c.ty0);
        tx1 = std::max(tx1, c.tx0 + c.ntx);
        ty1 = std::max(ty1, c.ty0 + c.nty);
    }
    tx0 -= kSlack;
    ty0 -= kSlack;
    tx1 += kSlack;
    ty1 += kSlack;
    grown.tx0 = tx0;
    grown.ty0 = ty0;
    grown.ntx = tx1 - tx0;
    grown.nty = ty1 - ty0;
    grown.image = QImage(grown.ntx * kTile, grown.nty * kTile, QImage::Format_Grayscale8);
    grown.image.fill(exporter::kGreyUnknown);
    grown.drawn.resize(static_cast<std::size_t>(grown.ntx) * grown.nty);
    if (keep) {
        for (int ty = c.ty0; ty < c.ty0 + c.nty; ++ty)
            for (int tx = c.tx0; tx < c.tx0 + c.ntx; ++tx)
                grown.drawn[static_cast<std::size_t>(ty - ty0) * grown.ntx + (tx - tx0)] =
                    std::move(c.drawn[static_cast<std::size_t>(ty - c.ty0) * c.ntx + (tx - c.tx0)]);
        // The old image's rows are the top cell rows first: it lands (ty1 - top) tiles down.
        const int dx = (c.tx0 - tx0) * kTile, dy = (ty1 - (c.ty0 + c.nty)) * kTile;
        for (int r = 0; r < c.image.height(); ++r)
            std::copy_n(c.image.constScanLine(r), c.image.width(),
                        grown.image.scanLine(r + dy) + dx);
    }
    c = std::move(grown);
}

void FrameRenderer::drawTile(Canvas::Drawn& d, int tx, int ty,
                             const std::shared_ptr<const map::TiledGrid::Tile>& tile) {
    Canvas& c = canvas_;
    const auto& grey = rawGrey();
    const int x = (tx - c.tx0) * kTile;
    // Cell row cy of the tile is image row top - cy (north up).
    const int top = (c.ty0 + c.nty - ty) * kTile - 1;
    d.tile = tile;
    d.x0 = d.y0 = kTile;
    d.x1 = d.y1 = -1;
    for (int cy = 0; cy < kTile; ++cy) {
        std::uint8_t* row = c.image.scanLine(top - cy) + x;
        if (!tile) {
            std::fill_n(row, kTile, exporter::kGreyUnknown);
            continue;
        }
        const std::int16_t* cells = &tile->cells[static_cast<std::size_t>(cy * kTile)];
        for (int cx = 0; cx < kTile; ++cx) {
            row[cx] = grey[static_cast<std::size_t>(cells[cx] + 32768)];
            if (row[cx] != exporter::kGreyUnknown) {
                d.x0 = std::min(d.x0, cx);
                d.x1 = std::max(d.x1, cx);
                d.y0 = std::min(d.y0, cy);
                d.y1 = std::max(d.y1, cy);
            }
        }
    }
}

void FrameRenderer::renderTiles(Frame& frame) {
    const map::TiledGrid& grid = *frame.snapshot->grid;
    int b_x0 = 0, b_y0 = 0, b_x1 = kTile, b_y1 = kTile;  // an empty grid: one unknown tile
    grid.bounds(b_x0, b_y0, b_x1, b_y1);
    const map::TiledGrid::Layout layout = grid.layout();
    map::TiledGrid::Layout needed = layout;
    if (needed.ntx == 0) needed = {0, 0, 1, 1};
    cover(needed, grid.resolution());
    Canvas& c = canvas_;
    // Every tile the canvas covers, against the grid's (null outside the grid's index).
    int k_x0 = std::numeric_limits<int>::max(), k_y0 = k_x0;
    int k_x1 = std::numeric_limits<int>::min(), k_y1 = k_x1;
    for (int ty = c.ty0; ty < c.ty0 + c.nty; ++ty)
        for (int tx = c.tx0; tx < c.tx0 + c.ntx; ++tx) {
            Canvas::Drawn& d = c.drawn[static_cast<std::size_t>(ty - c.ty0) * c.ntx + (tx - c.tx0)];
            const bool in = tx >= layout.tx0 && tx < layout.tx0 + layout.ntx && ty >= layout.ty0 &&
                            ty < layout.ty0 + layout.nty;
            static const std::shared_ptr<const map::TiledGrid::Tile> kNone;
            const auto& tile =
                in ? grid.tiles()[static_cast<std::size_t>(ty - layout.ty0) * layout.ntx +
                                  (tx - layout.tx0)]
                   : kNone;
            if (tile != d.tile) drawTile(d, tx, ty, tile);
            if (d.x1 < 0) continue;
            k_x0 = std::min(k_x0, tx * kTile + d.x0);
            k_x1 = std::max(k_x1, tx * kTile + d.x1);
            k_y0 = std::min(k_y0, ty * kTile + d.y0);
            k_y1 = std::max(k_y1, ty * kTile + d.y1);
        }
    // As render(): the known cells plus a margin within the grid's bounds, or the whole grid.
    int x0 = b_x0, x1 = b_x1 - 1, y0 = b_y0, y1 = b_y1 - 1;
    if (k_x1 >= k_x0) {
        x0 = std::max(b_x0, k_x0 - kCropMargin);
        x1 = std::min(b_x1 - 1, k_x1 + kCropMargin);
        y0 = std::max(b_y0, k_y0 - kCropMargin);
        y1 = std::min(b_y1 - 1, k_y1 + kCropMargin);
    }
    const int top = (c.ty0 + c.nty) * kTile - 1;  // the cell row of image row 0
    frame.map_image = c.image.copy(x0 - c.tx0 * kTile, top - y1, x1 - x0 + 1, y1 - y0 + 1);
    frame.map_resolution = grid.resolution();
    frame.map_x_min = x0 * frame.map_resolution;
    frame.map_y_max = (y1 + 1) * frame.map_resolution;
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
            if (frame->snapshot && frame->snapshot->grid)
                renderTiles(*frame);
            else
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
