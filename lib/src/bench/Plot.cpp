#include <rbpf/bench/Plot.h>
#include <rbpf/core/Errors.h>
#include <rbpf/core/NumberText.h>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace rbpf::bench {

namespace {

// A "nice" tick step (1, 2 or 5 times a power of ten) giving about `target` ticks.
double tickStep(double span, int target) {
    const double raw = span / target;
    const double p = std::pow(10.0, std::floor(std::log10(raw)));
    const double m = raw / p;
    return (m < 1.5 ? 1 : m < 3.5 ? 2 : m < 7.5 ? 5 : 10) * p;
}

std::string label(double v) { return formatNumber(std::abs(v) < 1e-12 ? 0.0 : v); }

}  // namespace

void writeLinePlot(const std::string& path, const std::string& title, const std::string& x_label,
                   const std::string& y_label, const std::vector<Series>& series, int width,
                   int height) {
    static const cv::Scalar kColours[] = {{200, 60, 30},  {30, 120, 220}, {40, 160, 40},
                                          {160, 40, 160}, {0, 160, 200},  {90, 90, 90},
                                          {30, 30, 200},  {150, 120, 0}};
    cv::Mat img(height, width, CV_8UC3, cv::Scalar(255, 255, 255));
    const int left = 80, right = 20, top = 40, bottom = 60;
    const cv::Rect area(left, top, width - left - right, height - top - bottom);
    const auto font = cv::FONT_HERSHEY_SIMPLEX;
    cv::putText(img, title, {left, 25}, font, 0.6, {0, 0, 0}, 1, cv::LINE_8);

    double x0 = std::numeric_limits<double>::infinity(), x1 = -x0, y0 = x0, y1 = -x0;
    for (const auto& s : series)
        for (std::size_t i = 0; i < std::min(s.x.size(), s.y.size()); ++i)
            if (std::isfinite(s.x[i]) && std::isfinite(s.y[i])) {
                x0 = std::min(x0, s.x[i]);
                x1 = std::max(x1, s.x[i]);
                y0 = std::min(y0, s.y[i]);
                y1 = std::max(y1, s.y[i]);
            }
    if (!std::isfinite(x0)) x0 = 0, x1 = 1, y0 = 0, y1 = 1;
    if (x1 - x0 < 1e-12) x0 -= 0.5, x1 += 0.5;
    y0 = std::min(y0, 0.0);
    if (y1 - y0 < 1e-12) y1 = y0 + 1.0;
    y1 += 0.05 * (y1 - y0);
    auto px = [&](double x) {
        return area.x + static_cast<int>(std::lround((x - x0) / (x1 - x0) * area.width));
    };
    auto py = [&](double y) {
        return area.y + area.height -
               static_cast<int>(std::lround((y - y0) / (y1 - y0) * area.height));
    };

    cv::rectangle(img, area, {0, 0, 0}, 1);
    const double xs = tickStep(x1 - x0, 8), ys = tickStep(y1 - y0, 6);
    for (double t = std::ceil(x0 / xs) * xs; t <= x1 + 1e-9 * xs; t += xs) {
        cv::line(img, {px(t), area.y + area.height}, {px(t), area.y + area.height + 5}, {0, 0, 0});
        cv::putText(img, label(t), {px(t) - 12, area.y + area.height + 20}, font, 0.4, {0, 0, 0}, 1,
                    cv::LINE_8);
    }
    for (double t = std::ceil(y0 / ys) * ys; t <= y1 + 1e-9 * ys; t += ys) {
        cv::line(img, {area.x - 5, py(t)}, {area.x, py(t)}, {0, 0, 0});
        cv::line(img, {area.x + 1, py(t)}, {area.x + area.width - 1, py(t)}, {230, 230, 230});
        cv::putText(img, label(t), {5, py(t) + 4}, font, 0.4, {0, 0, 0}, 1, cv::LINE_8);
    }
    cv::putText(img, x_label, {area.x + area.width / 2 - 40, height - 15}, font, 0.5, {0, 0, 0}, 1,
                cv::LINE_8);
    cv::putText(img, y_label, {5, top - 5}, font, 0.45, {0, 0, 0}, 1, cv::LINE_8);

    // The legend sits in the top-right corner, as wide as its longest label.
    int legend_text = 0;
    for (const auto& s : series) {
        int baseline = 0;
        legend_text =
            std::max(legend_text, cv::getTextSize(s.label, font, 0.45, 1, &baseline).width);
    }
    const int legend_x = area.x + area.width - legend_text - 45;
    for (std::size_t k = 0; k < series.size(); ++k) {
        const auto& s = series[k];
        const cv::Scalar colour = kColours[k % (sizeof kColours / sizeof kColours[0])];
        bool have_prev = false;
        cv::Point prev;
        const bool markers = s.x.size() <= 30;
        for (std::size_t i = 0; i < std::min(s.x.size(), s.y.size()); ++i) {
            if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) {
                have_prev = false;
                continue;
            }
            const cv::Point p(px(s.x[i]), py(s.y[i]));
            if (have_prev) cv::line(img, prev, p, colour, 2, cv::LINE_8);
            if (markers) cv::circle(img, p, 4, colour, cv::FILLED, cv::LINE_8);
            prev = p;
            have_prev = true;
        }
        const int ly = area.y + 18 + 18 * static_cast<int>(k);
        cv::line(img, {legend_x, ly - 4}, {legend_x + 25, ly - 4}, colour, 3);
        cv::putText(img, s.label, {legend_x + 32, ly}, font, 0.45, {0, 0, 0}, 1, cv::LINE_8);
    }
    bool ok = false;
    try {
        // Aliased lines and maximum compression keep a plot around 20-40 kB for the repository.
        ok = cv::imwrite(path, img, {cv::IMWRITE_PNG_COMPRESSION, 9});
    } catch (const cv::Exception&) {
        ok = false;
    }
    if (!ok) throw IoError(path + ": cannot write plot");
}

}  // namespace rbpf::bench
