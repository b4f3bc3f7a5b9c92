#pragma once

// Turns frames' snapshots into map images on a helper thread, so rasterizing a large grid
// (tens of ms) neither slows the filter thread nor the GUI thread. Frames come out in the
// order they went in.

#include "Frame.h"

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

    /// Queues `frame` (its map_image is filled from frame->snapshot->map).
    void submit(std::shared_ptr<Frame> frame);
    /// True while a frame is queued or being rendered (throttled frames are skipped then).
    bool busy() const;

    /// Fills frame.map_image (rasterizeMap's grey levels at its default thresholds, cropped to
    /// the known cells plus a 10-cell margin) and its georeference. Reads the raw cells with
    /// a precomputed classification, ~5x faster than rasterizeMap on a large grid.
    static void render(Frame& frame);

   private:
    void loop();

    std::function<void(FramePtr)> deliver_;
    mutable std::mutex mutex_;
    std::condition_variable wake_;
    std::deque<std::shared_ptr<Frame>> queue_;
    bool working_ = false;
    bool stop_ = false;
    std::thread thread_;
};

}  // namespace rbpf::gui
