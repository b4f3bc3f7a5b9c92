#include "FrameRenderer.h"

#include <rbpf/export/MapImage.h>

#include <mrpt/maps/COccupancyGridMap2D.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <utility>

namespace rbpf::gui {

namespace {
/// A pre-allocated grid is mostly unknown: crop to the known cells plus a margin so the view
/// fits and draws only what was mapped.
QImage cropKnown(const exporter::GreyImage& grey, int& col0, int& row0) {
    constexpr int kMargin = 10;
    int c_min = grey.width, c_max = -1, r_min = grey.height, r_max = -1;
    for (int r = 0; r < grey.height; ++r) {
        const std::uint8_t* row = grey.pixels.data() + static_cast<std::size_t>(r) * grey.width;
        for (int c = 0; c < grey.width; ++c) {
            if (row[c] == exporter::kGreyUnknown) continue;
            c_min = std::min(c_min, c);
            c_max = std::max(c_max, c);
            r_min = std::min(r_min, r);
            r_max = std::max(r_max, r);
        }
    }
    if (c_max < 0) {  // nothing known yet: the whole grid
        c_min = r_min = 0;
        c_max = grey.width - 1;
        r_max = grey.height - 1;
    }
    col0 = std::max(0, c_min - kMargin);
    row0 = std::max(0, r_min - kMargin);
    const int w = std::min(grey.width - 1, c_max + kMargin) - col0 + 1;
    const int h = std::min(grey.height - 1, r_max + kMargin) - row0 + 1;
    QImage image(w, h, QImage::Format_Grayscale8);
    for (int r = 0; r < h; ++r) {
        std::memcpy(image.scanLine(r),
                    grey.pixels.data() + static_cast<std::size_t>(r + row0) * grey.width + col0,
                    static_cast<std::size_t>(w));
    }
    return image;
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
    int col0 = 0, row0 = 0;
    frame.map_image = cropKnown(exporter::rasterizeMap(grid), col0, row0);
    frame.map_resolution = grid.getResolution();
    frame.map_x_min = grid.getXMin() + col0 * frame.map_resolution;
    frame.map_y_max = grid.getYMax() - row0 * frame.map_resolution;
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
