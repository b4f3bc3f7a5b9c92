#pragma once

// Qt Charts of the run: N_eff with the beta*N resampling threshold, the weight histogram of the
// current particles, alpha, milliseconds per step and scan-match quality, against the step.

#include "Frame.h"

#include <QElapsedTimer>
#include <QWidget>

#include <vector>

namespace QtCharts {
class QChart;
class QChartView;
class QLineSeries;
class QValueAxis;
}  // namespace QtCharts

namespace rbpf::gui {

class PlotPanel : public QWidget {
    Q_OBJECT
   public:
    explicit PlotPanel(QWidget* parent = nullptr);

    /// Forgets every statistic (a new run).
    void reset();
    /// The resampling threshold beta*N to draw on the N_eff plot; <= 0: none.
    void setThreshold(double threshold);
    /// Takes the frame's new statistics; redraws at most 4 times a second unless `force`.
    void addFrame(const Frame& frame, bool force);
    const std::vector<filter::StepStats>& stats() const { return stats_; }

   private:
    struct Plot {
        QtCharts::QChartView* view = nullptr;
        QtCharts::QLineSeries* series = nullptr;
        QtCharts::QValueAxis* x = nullptr;
        QtCharts::QValueAxis* y = nullptr;
    };
    Plot makePlot(const QString& title, const QString& y_title);
    void redraw(const Frame& frame);

    std::vector<filter::StepStats> stats_;
    Plot n_eff_, alpha_, ms_, quality_;
    QtCharts::QLineSeries* threshold_series_ = nullptr;
    double threshold_ = 0.0;
    Plot hist_;
    QElapsedTimer since_redraw_;
};

}  // namespace rbpf::gui
