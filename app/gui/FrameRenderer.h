#pragma once

// Turns frames' snapshots into map images on a helper thread, so rasterizing a large grid
// (tens of ms) neither slows the filter thread nor the GUI thread. Frames come out in the
// order they went in.

#include "Frame.h"

#include <rbpf/map/TiledGrid.h>

#include <QImage>

#include <condition_variable>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <thread>

namespace rbpf::gui {

class FrameRenderer {
   public:
    /// `deliver` is called on the helper thread with each finished frame.
    explicit FrameRenderer(std::function<void(FramePtr)> deliver);
    ~FrameRenderer();
    FrameRenderer(const FrameRenderer&) = delete;
    FrameRenderer& operator=(const FrameRenderer&) = delete;

    /// Queues `frame` (its map_image is filled from its snapshot: from the tiles of
    /// snapshot->grid that changed since the frame before, else from snapshot->map).
    void submit(std::shared_ptr<Frame> frame);
    /// True while a frame is queued or being rendered (throttled frames are skipped then).
    bool busy() const;

    /// Fills frame.map_image (rasterizeMap's grey levels at its default thresholds, cropped to
    /// the known cells plus a 10-cell margin) and its georeference. Reads the raw cells with
    /// a precomputed classification, ~5x faster than rasterizeMap on a large grid.
    static void render(Frame& frame);
    /// The same image from snapshot->grid, redrawing into a kept canvas only the tiles that
    /// are other tile objects than those drawn for an earlier frame (copy on write makes a
    /// changed tile a new object; the canvas holds the ones it drew, so none changes in place).
    void renderTiles(Frame& frame);

   private:
    /// The best particle's map as grey levels, tile by tile: covers tiles [tx0, tx0 + ntx) x
    /// [ty0, ty0 + nty), north up (image row 0 is the top cell row).
    struct Canvas {
        double resolution = 0.0;
        int tx0 = 0, ty0 = 0, ntx = 0, nty = 0;
        QImage image;
        struct Drawn {
            std::shared_ptr<const map::TiledGrid::Tile> tile;  ///< null: drawn unknown
            int x0 = 0, y0 = 0, x1 = -1, y1 = -1;              ///< its known cells' box, tile cells
        };
        std::vector<Drawn> drawn;  ///< row-major over the tiles covered
    };
    /// Makes the canvas cover `layout` (at `resolution`), keeping what it has drawn.
    void cover(const map::TiledGrid::Layout& layout, double resolution);
    void drawTile(Canvas::Drawn& d, int tx, int ty,
                  const std::shared_ptr<const map::TiledGrid::Tile>& tile);
    void loop();

    Canvas canvas_;  ///< the renderer thread's only
    std::function<void(FramePtr)> deliver_;
    mutable std::mutex mutex_;
    std::condition_variable wake_;
    std::deque<std::shared_ptr<Frame>> queue_;
    bool working_ = false;
    bool stop_ = false;
    std::thread thread_;
};

}  // namespace rbpf::gui
