#pragma once

#include <string>
#include <vector>

namespace rbpf::bench {

/// One line of a plot: points (x, y) joined in order; non-finite points are skipped.
struct Series {
    std::string label;
    std::vector<double> x, y;
};

/// A small line-plot PNG drawn with OpenCV (axes, ticks, legend). Throws IoError naming `path`
/// when it cannot be written. Empty series give an empty frame with the title.
void writeLinePlot(const std::string& path, const std::string& title, const std::string& x_label,
                   const std::string& y_label, const std::vector<Series>& series, int width = 800,
                   int height = 500);

}  // namespace rbpf::bench
