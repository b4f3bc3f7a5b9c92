#pragma once

// Qt Charts of the run: N_eff with the beta*N resampling threshold, the weight histogram of the
// current particles, alpha, milliseconds per step, scan-match quality, the particles' diversity
// (distinct ancestors, resamplings marked) and, with a reference, the best path's position and
// heading error against it, against the step. A click on the error or diversity plot asks to
// seek to that step.

#include "Frame.h"

#include <rbpf/eval/Ate.h>

#include <QElapsedTimer>
#include <QWidget>

#include <optional>
#include <vector>

namespace QtCharts {
class QChart;
class QChartView;
class QLineSeries;
class QScatterSeries;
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
    /// The best path's errors against the reference (the last score); none: no reference.
    void setReferenceErrors(const std::optional<eval::AteResult>& ate);
    /// What the error plot shows now: (step, position error m) and (step, heading error deg).
    QVector<QPointF> positionErrorPoints() const;
    QVector<QPointF> headingErrorPoints() const;
    /// The chart views, for tests that click them.
    QtCharts::QChartView* errorView() const { return error_.view; }
    QtCharts::QChartView* diversityView() const { return diversity_.view; }
    /// The title a plot shows now (it says so when the filter does not report the figure).
    QString qualityTitle() const;

   signals:
    /// A click on the error or diversity plot: seek so that `steps` steps are processed.
    void seekRequested(std::size_t steps);

   protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

   private:
    struct Plot {
        QString title;  ///< its own title, before any note
        QtCharts::QChartView* view = nullptr;
        QtCharts::QLineSeries* series = nullptr;
        QtCharts::QValueAxis* x = nullptr;
        QtCharts::QValueAxis* y = nullptr;
    };
    Plot makePlot(const QString& title, const QString& y_title);
    void redraw(const Frame& frame);

    std::vector<filter::StepStats> stats_;
    Plot n_eff_, alpha_, ms_, quality_, diversity_, error_;
    QtCharts::QScatterSeries* resampling_marks_ = nullptr;
    QtCharts::QLineSeries* heading_series_ = nullptr;
    QtCharts::QValueAxis* heading_axis_ = nullptr;
    std::optional<eval::AteResult> errors_;
    QtCharts::QLineSeries* threshold_series_ = nullptr;
    double threshold_ = 0.0;
    Plot hist_;
    QElapsedTimer since_redraw_;
};

}  // namespace rbpf::gui
