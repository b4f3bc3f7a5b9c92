#pragma once

// Qt Charts of the run: N_eff with the beta*N resampling threshold, the weight histogram of the
// current particles, the current scan (ranges by beam angle, beams without a return and invalid
// ones marked), milliseconds per step, two of the figures the filter reports by name (its
// StepStats diagnostics, each plot with a chooser), the particles' diversity (distinct
// ancestors; resamplings and the steps of the filter's Event diagnostics marked) and, with a
// reference, the best path's position and heading error against it, against the step. A click
// on the error or diversity plot asks to seek to that step.

#include "Frame.h"

#include <rbpf/eval/Ate.h>

#include <QElapsedTimer>
#include <QStringList>
#include <QWidget>

#include <optional>
#include <vector>

class QComboBox;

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
    /// A comparison's second filter, named `name`: N_eff, time per step and diversity get a
    /// second series for it (empty name: the comparison ended, the series go).
    void setCompare(const QString& name);
    /// Takes a frame of the comparison's second filter.
    void addCompareFrame(const Frame& frame);
    /// What the second N_eff series shows now: (step, N_eff).
    QVector<QPointF> compareNEffPoints() const;
    /// The best path's errors against the reference (the last score); none: no reference.
    void setReferenceErrors(const std::optional<eval::AteResult>& ate);
    /// What the error plot shows now: (step, position error m) and (step, heading error deg).
    QVector<QPointF> positionErrorPoints() const;
    QVector<QPointF> headingErrorPoints() const;
    /// The chart views, for tests that click them.
    QtCharts::QChartView* errorView() const { return error_.view; }
    QtCharts::QChartView* diversityView() const { return diversity_.view; }
    /// What the scan inspector shows of the current scan: returns, beams without a return (at or
    /// beyond the sensor's range, drawn at it) and invalid beams (NaN, negative, too short).
    struct ScanCounts {
        int returns = 0, no_return = 0, invalid = 0;
    };
    ScanCounts scanCounts() const { return scan_counts_; }
    QString scanTitle() const;
    /// The names of the figures the filter reported so far, in the order it first did.
    QStringList diagnosticNames() const;
    /// Diagnostic plot `k` (0 or 1): its chooser, and the title it shows now (it says so when
    /// the filter reports nothing by name).
    QComboBox* diagnosticChoice(int k) const { return diagnostic_[k].choice; }
    QString diagnosticTitle(int k) const;
    /// The points diagnostic plot `k` shows now: (step, value).
    QVector<QPointF> diagnosticPoints(int k) const;

   signals:
    /// A click on the error or diversity plot: seek so that `steps` steps are processed.
    void seekRequested(std::size_t steps);

   protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

   private:
    struct Plot {
        QString base;   ///< its name
        QString title;  ///< its own title (the name, and what a comparison adds), before any note
        QtCharts::QChartView* view = nullptr;
        QtCharts::QLineSeries* series = nullptr;
        QtCharts::QValueAxis* x = nullptr;
        QtCharts::QValueAxis* y = nullptr;
    };
    struct DiagnosticPlot {
        Plot plot;
        QWidget* box = nullptr;  ///< the chooser above the chart
        QComboBox* choice = nullptr;
    };
    Plot makePlot(const QString& title, const QString& y_title);
    void redraw(const Frame& frame);
    void updateDiagnosticChoices();
    void drawDiagnostic(DiagnosticPlot& d, double x_max);

    void drawCompare(double x_max);
    void drawScan(const Frame& frame);

    std::vector<filter::StepStats> stats_;
    Plot n_eff_, ms_, diversity_, error_;
    /// The comparison's second filter: its stats and a second series on N_eff, ms, diversity.
    QString compare_name_;
    std::vector<filter::StepStats> compare_stats_;
    QtCharts::QLineSeries *compare_n_eff_ = nullptr, *compare_ms_ = nullptr,
                          *compare_diversity_ = nullptr;
    /// The scan inspector: the current scan's ranges against the beam angle.
    Plot scan_;
    QtCharts::QScatterSeries *scan_no_return_ = nullptr, *scan_invalid_ = nullptr,
                             *scan_returns_ = nullptr;
    ScanCounts scan_counts_;
    DiagnosticPlot diagnostic_[2];
    QStringList diagnostic_names_;
    std::vector<bool> diagnostic_is_mean_;
    int choices_listed_ = 0;  ///< names the choosers list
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
