#include "PlotPanel.h"

#include <rbpf/io/Step.h>

#include <QComboBox>
#include <QEvent>
#include <QGridLayout>
#include <QMouseEvent>
#include <QVBoxLayout>
#include <QtCharts/QChart>
#include <QtCharts/QChartView>
#include <QtCharts/QLegend>
#include <QtCharts/QLineSeries>
#include <QtCharts/QScatterSeries>
#include <QtCharts/QValueAxis>

#include <algorithm>
#include <cmath>

using namespace QtCharts;

namespace rbpf::gui {

namespace {
constexpr int kHistogramBins = 20;
constexpr qint64 kRedrawMs = 250;
}  // namespace

PlotPanel::Plot PlotPanel::makePlot(const QString& title, const QString& y_title) {
    Plot p;
    p.base = p.title = title;
    auto* chart = new QChart();
    chart->setTitle(title);
    chart->legend()->hide();
    chart->setMargins(QMargins(2, 2, 2, 2));
    p.series = new QLineSeries(chart);
    chart->addSeries(p.series);
    p.x = new QValueAxis(chart);
    p.x->setTitleText(tr("step"));
    p.x->setLabelFormat("%d");
    p.y = new QValueAxis(chart);
    p.y->setTitleText(y_title);
    chart->addAxis(p.x, Qt::AlignBottom);
    chart->addAxis(p.y, Qt::AlignLeft);
    p.series->attachAxis(p.x);
    p.series->attachAxis(p.y);
    p.x->setRange(0.0, 10.0);
    p.view = new QChartView(chart, this);
    p.view->setRenderHint(QPainter::Antialiasing);
    p.view->setMinimumSize(220, 160);
    return p;
}

PlotPanel::PlotPanel(QWidget* parent) : QWidget(parent) {
    n_eff_ = makePlot(tr("N_eff (dashed: beta N)"), tr("N"));
    threshold_series_ = new QLineSeries(n_eff_.view->chart());
    threshold_series_->setPen(QPen(Qt::red, 1.5, Qt::DashLine));
    n_eff_.view->chart()->addSeries(threshold_series_);
    threshold_series_->attachAxis(n_eff_.x);
    threshold_series_->attachAxis(n_eff_.y);
    ms_ = makePlot(tr("time per step"), tr("ms"));
    for (int k = 0; k < 2; ++k) {
        DiagnosticPlot& d = diagnostic_[k];
        d.plot = makePlot(tr("reported by the filter"), tr("value"));
        d.box = new QWidget(this);
        auto* column = new QVBoxLayout(d.box);
        column->setContentsMargins(0, 0, 0, 0);
        column->setSpacing(0);
        d.choice = new QComboBox(d.box);
        d.choice->setObjectName(QString("diagnosticChoice%1").arg(k));
        d.choice->setToolTip(tr("Which of the figures this filter reports to plot"));
        d.choice->setEnabled(false);  // until the filter reports one
        column->addWidget(d.choice);
        column->addWidget(d.plot.view, 1);
        connect(d.choice, &QComboBox::currentTextChanged, this, [this, k] {
            drawDiagnostic(diagnostic_[k],
                           std::max<double>(10.0, static_cast<double>(stats_.size())));
        });
    }

    hist_ = makePlot(tr("weight histogram"), tr("particles"));
    hist_.x->setTitleText(tr("weight / largest weight"));
    hist_.x->setLabelFormat("%.1f");
    hist_.x->setRange(0.0, 1.0);
    hist_.y->setLabelFormat("%d");
    hist_.series->setPen(QPen(QColor(40, 110, 200), 2.0));

    diversity_ = makePlot(tr("diversity: distinct ancestors (dots: resampling)"), tr("ancestors"));
    resampling_marks_ = new QScatterSeries(diversity_.view->chart());
    resampling_marks_->setMarkerSize(5.0);
    resampling_marks_->setColor(QColor(200, 60, 40));
    resampling_marks_->setBorderColor(QColor(200, 60, 40));
    diversity_.view->chart()->addSeries(resampling_marks_);
    resampling_marks_->attachAxis(diversity_.x);
    resampling_marks_->attachAxis(diversity_.y);

    const auto secondSeries = [](Plot& p) {
        auto* series = new QLineSeries(p.view->chart());
        series->setPen(QPen(QColor(220, 120, 0), 1.5, Qt::DashLine));
        p.view->chart()->addSeries(series);
        series->attachAxis(p.x);
        series->attachAxis(p.y);
        series->setVisible(false);
        return series;
    };
    compare_n_eff_ = secondSeries(n_eff_);
    compare_ms_ = secondSeries(ms_);
    compare_diversity_ = secondSeries(diversity_);

    scan_ = makePlot(tr("scan"), tr("range (m)"));
    scan_.x->setTitleText(tr("beam angle (deg)"));
    scan_.x->setRange(-180.0, 180.0);
    scan_.series->setVisible(false);
    const auto scatter = [this](const QColor& colour, double size) {
        auto* s = new QScatterSeries(scan_.view->chart());
        s->setMarkerSize(size);
        s->setColor(colour);
        s->setBorderColor(colour);
        scan_.view->chart()->addSeries(s);
        s->attachAxis(scan_.x);
        s->attachAxis(scan_.y);
        return s;
    };
    scan_returns_ = scatter(QColor(40, 110, 200), 3.5);
    scan_no_return_ = scatter(QColor(150, 150, 150), 4.0);
    scan_invalid_ = scatter(QColor(210, 40, 40), 5.0);

    error_ = makePlot(tr("best path against the reference (click: seek there)"), tr("m"));
    error_.view->setMinimumSize(440, 240);
    error_.series->setName(tr("position (m)"));
    heading_series_ = new QLineSeries(error_.view->chart());
    heading_series_->setName(tr("heading (deg)"));
    error_.view->chart()->addSeries(heading_series_);
    heading_axis_ = new QValueAxis(error_.view->chart());
    heading_axis_->setTitleText(tr("deg"));
    error_.view->chart()->addAxis(heading_axis_, Qt::AlignRight);
    heading_series_->attachAxis(error_.x);
    heading_series_->attachAxis(heading_axis_);
    error_.view->chart()->legend()->show();
    error_.view->chart()->legend()->setAlignment(Qt::AlignRight);
    for (Plot* p : {&error_, &diversity_}) {
        p->view->viewport()->installEventFilter(this);
        p->view->setCursor(Qt::PointingHandCursor);
    }

    auto* grid = new QGridLayout(this);
    grid->setContentsMargins(0, 0, 0, 0);
    grid->addWidget(n_eff_.view, 0, 0);
    grid->addWidget(hist_.view, 0, 1);
    grid->addWidget(diagnostic_[0].box, 0, 2);
    grid->addWidget(ms_.view, 1, 0);
    grid->addWidget(diagnostic_[1].box, 1, 1);
    grid->addWidget(diversity_.view, 1, 2);
    grid->addWidget(scan_.view, 2, 0);
    grid->addWidget(error_.view, 2, 1, 1, 2);
    setReferenceErrors(std::nullopt);
    since_redraw_.start();
}

void PlotPanel::setReferenceErrors(const std::optional<eval::AteResult>& ate) {
    errors_ = ate;
    QVector<QPointF> pos = positionErrorPoints(), head = headingErrorPoints();
    error_.series->replace(pos);
    heading_series_->replace(head);
    error_.view->chart()->setTitle(
        errors_ ? error_.title
                : error_.title + tr(" - no reference (File > Load reference trajectory...)"));
    double p_max = 0.0, h_max = 0.0;
    for (const QPointF& p : pos) p_max = std::max(p_max, p.y());
    for (const QPointF& p : head) h_max = std::max(h_max, std::fabs(p.y()));
    error_.x->setRange(0.0, std::max<double>(10.0, static_cast<double>(stats_.size())));
    error_.y->setRange(0.0, p_max > 0.0 ? p_max * 1.08 : 1.0);
    heading_axis_->setRange(-(h_max > 0.0 ? h_max * 1.08 : 1.0), h_max > 0.0 ? h_max * 1.08 : 1.0);
}

QVector<QPointF> PlotPanel::positionErrorPoints() const {
    QVector<QPointF> pts;
    if (!errors_) return pts;
    for (std::size_t i = 0; i < errors_->errors.size(); ++i)
        pts.append(QPointF(static_cast<double>(errors_->indices[i] + 1), errors_->errors[i]));
    return pts;
}

QVector<QPointF> PlotPanel::headingErrorPoints() const {
    QVector<QPointF> pts;
    if (!errors_) return pts;
    for (std::size_t i = 0; i < errors_->heading_errors.size(); ++i)
        pts.append(QPointF(static_cast<double>(errors_->indices[i] + 1),
                           errors_->heading_errors[i] * 180.0 / M_PI));
    return pts;
}

void PlotPanel::setCompare(const QString& name) {
    compare_name_ = name;
    compare_stats_.clear();
    for (QLineSeries* series : {compare_n_eff_, compare_ms_, compare_diversity_}) {
        series->clear();
        series->setName(name);
        series->setVisible(!name.isEmpty());
    }
    // The second filter's series are orange and dashed; the titles say whose they are.
    for (Plot* p : {&n_eff_, &ms_, &diversity_}) {
        p->title = name.isEmpty() ? p->base : p->base + tr(" - orange: %1").arg(name);
        p->view->chart()->setTitle(p->title);
    }
}

void PlotPanel::addCompareFrame(const Frame& frame) {
    if (compare_name_.isEmpty()) return;
    compare_stats_.resize(std::min(compare_stats_.size(), frame.first_index));
    compare_stats_.insert(compare_stats_.end(), frame.new_stats.begin(), frame.new_stats.end());
    drawCompare(std::max<double>(10.0, static_cast<double>(stats_.size())));
}

QVector<QPointF> PlotPanel::compareNEffPoints() const { return compare_n_eff_->pointsVector(); }

void PlotPanel::drawCompare(double x_max) {
    if (compare_name_.isEmpty()) return;
    QVector<QPointF> n_eff, ms, diversity;
    for (const auto& s : compare_stats_) {
        const double x = static_cast<double>(s.index + 1);
        if (std::isfinite(s.n_eff)) n_eff.append({x, s.n_eff});
        ms.append({x, s.ms});
        if (s.distinct_ancestors > 0)
            diversity.append({x, static_cast<double>(s.distinct_ancestors)});
    }
    compare_n_eff_->replace(n_eff);
    compare_ms_->replace(ms);
    compare_diversity_->replace(diversity);
    // Both series within the axes.
    const auto top = [](const QVector<QPointF>& pts, double floor) {
        for (const QPointF& p : pts) floor = std::max(floor, p.y());
        return floor;
    };
    for (auto [plot, pts] :
         {std::pair{&n_eff_, &n_eff}, std::pair{&ms_, &ms}, std::pair{&diversity_, &diversity}}) {
        plot->x->setRange(0.0, x_max);
        if (!pts->isEmpty()) plot->y->setMax(std::max(plot->y->max(), top(*pts, 0.0) * 1.08));
    }
}

QString PlotPanel::scanTitle() const { return scan_.view->chart()->title(); }

void PlotPanel::drawScan(const Frame& frame) {
    QVector<QPointF> returns, none, invalid;
    double top = 1.0;
    if (frame.step) {
        const io::Scan& scan = frame.step->scan;
        const double deg = 180.0 / M_PI;
        const double max_range = scan.max_range > 0 ? scan.max_range : 1.0;
        for (std::size_t k = 0; k < scan.size(); ++k) {
            const double a = (scan.sensor_pose.theta + scan.angle(k)) * deg;
            const double r = scan.ranges[k];
            if (k < scan.valid.size() && scan.valid[k]) {
                returns.append({a, r});
                top = std::max(top, r);
            } else if (std::isfinite(r) && r >= max_range) {
                none.append({a, max_range});
            } else {
                invalid.append({a, std::isfinite(r) ? std::clamp(r, 0.0, max_range) : 0.0});
            }
        }
        if (!none.isEmpty()) top = std::max(top, max_range);
    }
    scan_returns_->replace(returns);
    scan_no_return_->replace(none);
    scan_invalid_->replace(invalid);
    scan_.y->setRange(0.0, top * 1.05);
    scan_counts_ = {static_cast<int>(returns.size()), static_cast<int>(none.size()),
                    static_cast<int>(invalid.size())};
    scan_.view->chart()->setTitle(
        frame.step ? tr("scan %1: %2 returns, %3 no return (grey), %4 invalid (red)")
                         .arg(frame.step->index + 1)
                         .arg(returns.size())
                         .arg(none.size())
                         .arg(invalid.size())
                   : scan_.title);
}

QStringList PlotPanel::diagnosticNames() const { return diagnostic_names_; }

QString PlotPanel::diagnosticTitle(int k) const {
    return diagnostic_[k].plot.view->chart()->title();
}

QVector<QPointF> PlotPanel::diagnosticPoints(int k) const {
    return diagnostic_[k].plot.series->pointsVector();
}

void PlotPanel::updateDiagnosticChoices() {
    for (DiagnosticPlot& d : diagnostic_) d.choice->setEnabled(!diagnostic_names_.isEmpty());
    if (diagnostic_names_.size() == choices_listed_) return;
    choices_listed_ = diagnostic_names_.size();
    // Each plot starts on one of the filter's per-step values (Means first), a different one
    // for each plot; a choice the user made stays.
    std::vector<int> order;
    for (int i = 0; i < diagnostic_names_.size(); ++i)
        if (diagnostic_is_mean_[static_cast<std::size_t>(i)]) order.push_back(i);
    for (int i = 0; i < diagnostic_names_.size(); ++i)
        if (!diagnostic_is_mean_[static_cast<std::size_t>(i)]) order.push_back(i);
    for (int k = 0; k < 2; ++k) {
        QComboBox* c = diagnostic_[k].choice;
        const QString current = c->currentText();
        c->blockSignals(true);
        c->clear();
        c->addItems(diagnostic_names_);
        const int pick =
            !current.isEmpty()
                ? c->findText(current)
                : order[std::min<std::size_t>(static_cast<std::size_t>(k), order.size() - 1)];
        c->setCurrentIndex(pick);
        c->blockSignals(false);
    }
}

void PlotPanel::drawDiagnostic(DiagnosticPlot& d, double x_max) {
    const std::string name = d.choice->currentText().toStdString();
    QVector<QPointF> pts;
    double lo = 0.0, hi = 1e-9;
    if (!name.empty()) {
        pts.reserve(static_cast<int>(stats_.size()));
        for (const auto& s : stats_) {
            const double v = s.diagnostic(name);
            if (!std::isfinite(v)) continue;
            pts.append(QPointF(static_cast<double>(s.index + 1), v));
            hi = std::max(hi, v);
            lo = std::min(lo, v);
        }
    }
    d.plot.series->replace(pts);
    d.plot.x->setRange(0.0, x_max);
    d.plot.y->setRange(lo, pts.isEmpty() ? 1.0 : hi * 1.08);
    d.plot.view->chart()->setTitle(
        name.empty() ? (stats_.empty() ? d.plot.title
                                       : d.plot.title + tr(" - nothing reported by this filter"))
                     : QString::fromStdString(name));
}

bool PlotPanel::eventFilter(QObject* watched, QEvent* event) {
    if (event->type() == QEvent::MouseButtonPress) {
        const auto* mouse = static_cast<QMouseEvent*>(event);
        for (Plot* p : {&error_, &diversity_}) {
            if (watched != p->view->viewport() || mouse->button() != Qt::LeftButton) continue;
            QChart* chart = p->view->chart();
            const QPointF value = chart->mapToValue(
                chart->mapFromScene(p->view->mapToScene(mouse->pos())), p->series);
            if (stats_.empty() || !std::isfinite(value.x())) return true;
            const double last = static_cast<double>(stats_.back().index + 1);
            emit seekRequested(
                static_cast<std::size_t>(std::lround(std::clamp(value.x(), 1.0, last))));
            return true;
        }
    }
    return QWidget::eventFilter(watched, event);
}

void PlotPanel::reset() {
    stats_.clear();
    diagnostic_names_.clear();
    diagnostic_is_mean_.clear();
    choices_listed_ = 0;
    for (DiagnosticPlot& d : diagnostic_) {
        d.choice->blockSignals(true);
        d.choice->clear();
        d.choice->setEnabled(false);
        d.choice->blockSignals(false);
    }
    for (Plot* p : {&n_eff_, &ms_, &diagnostic_[0].plot, &diagnostic_[1].plot, &diversity_}) {
        p->series->clear();
        p->x->setRange(0.0, 10.0);
        p->view->chart()->setTitle(p->title);
    }
    threshold_series_->clear();
    resampling_marks_->clear();
    for (QScatterSeries* series : {scan_returns_, scan_no_return_, scan_invalid_}) series->clear();
    scan_counts_ = {};
    scan_.view->chart()->setTitle(scan_.title);
    hist_.series->clear();
    setReferenceErrors(std::nullopt);
}

void PlotPanel::setThreshold(double threshold) { threshold_ = threshold; }

void PlotPanel::addFrame(const Frame& frame, bool force) {
    stats_.resize(std::min(stats_.size(), frame.first_index));
    stats_.insert(stats_.end(), frame.new_stats.begin(), frame.new_stats.end());
    // The names the filter reports, from the new steps only (a run never loses one).
    for (const auto& st : frame.new_stats)
        for (const auto& d : st.diagnostics) {
            const QString name = QString::fromStdString(d.name);
            if (diagnostic_names_.contains(name)) continue;
            diagnostic_names_.append(name);
            diagnostic_is_mean_.push_back(d.kind == filter::Diagnostic::Kind::Mean);
        }
    if (!force && since_redraw_.elapsed() < kRedrawMs) return;
    redraw(frame);
    since_redraw_.restart();
}

void PlotPanel::redraw(const Frame& frame) {
    struct Field {
        Plot* plot;
        double filter::StepStats::*member;
    };
    const Field fields[] = {{&n_eff_, &filter::StepStats::n_eff}, {&ms_, &filter::StepStats::ms}};
    const double x_max = std::max<double>(10.0, static_cast<double>(stats_.size()));
    updateDiagnosticChoices();
    for (DiagnosticPlot& d : diagnostic_) drawDiagnostic(d, x_max);
    for (const Field& f : fields) {
        QVector<QPointF> pts;
        pts.reserve(static_cast<int>(stats_.size()));
        double lo = 0.0, hi = 1e-9;
        for (const auto& s : stats_) {
            const double v = s.*(f.member);
            if (!std::isfinite(v)) continue;
            pts.append(QPointF(static_cast<double>(s.index + 1), v));
            hi = std::max(hi, v);
            lo = std::min(lo, v);
        }
        f.plot->series->replace(pts);
        f.plot->x->setRange(0.0, x_max);
        const bool unreported = pts.isEmpty() && !stats_.empty();
        f.plot->view->chart()->setTitle(
            unreported ? f.plot->title + tr(" - not reported by this filter") : f.plot->title);
        if (pts.isEmpty())
            f.plot->y->setRange(0.0, 1.0);
        else
            f.plot->y->setRange(lo, hi * 1.08);
    }
    // Diversity: distinct ancestors per step, the steps that resampled marked on the line.
    QVector<QPointF> ancestors, marks;
    double top_ancestors = 1.0;
    for (const auto& s : stats_) {
        if (s.distinct_ancestors == 0) continue;  // not reported
        const QPointF p(static_cast<double>(s.index + 1),
                        static_cast<double>(s.distinct_ancestors));
        ancestors.append(p);
        bool event = false;
        for (const auto& d : s.diagnostics)
            event = event || (d.kind == filter::Diagnostic::Kind::Event && d.value > 0.0);
        if (s.resampled || event) marks.append(p);
        top_ancestors = std::max(top_ancestors, p.y());
    }
    diversity_.series->replace(ancestors);
    resampling_marks_->replace(marks);
    diversity_.x->setRange(0.0, x_max);
    diversity_.y->setRange(0.0, top_ancestors * 1.08);
    diversity_.view->chart()->setTitle(ancestors.isEmpty() && !stats_.empty()
                                           ? diversity_.title + tr(" - not reported by this filter")
                                           : diversity_.title);
    error_.x->setRange(0.0, x_max);
    if (threshold_ > 0.0) {
        threshold_series_->replace(QVector<QPointF>{{0.0, threshold_}, {x_max, threshold_}});
        const double particles =
            stats_.empty() ? threshold_ : static_cast<double>(stats_.back().particles);
        n_eff_.y->setRange(0.0, std::max(particles, threshold_) * 1.05);
    }
    std::vector<int> bins(kHistogramBins, 0);
    if (frame.snapshot && !frame.snapshot->particles.empty()) {
        double w_max = 0.0;
        for (const auto& p : frame.snapshot->particles) w_max = std::max(w_max, p.weight);
        for (const auto& p : frame.snapshot->particles) {
            const int b = w_max > 0 ? static_cast<int>(p.weight / w_max * kHistogramBins) : 0;
            ++bins[static_cast<std::size_t>(std::clamp(b, 0, kHistogramBins - 1))];
        }
    }
    // A step outline of the bins (x: weight relative to the largest, bin edges).
    QVector<QPointF> outline;
    int top = 1;
    for (int i = 0; i < kHistogramBins; ++i) {
        const double x0 = static_cast<double>(i) / kHistogramBins,
                     x1 = static_cast<double>(i + 1) / kHistogramBins;
        const double c = bins[static_cast<std::size_t>(i)];
        outline << QPointF(x0, 0.0) << QPointF(x0, c) << QPointF(x1, c) << QPointF(x1, 0.0);
        top = std::max(top, bins[static_cast<std::size_t>(i)]);
    }
    hist_.series->replace(outline);
    hist_.y->setRange(0, top * 1.1);
    drawCompare(x_max);
    drawScan(frame);
}

}  // namespace rbpf::gui
