#include "PlotPanel.h"

#include <QGridLayout>
#include <QtCharts/QChart>
#include <QtCharts/QChartView>
#include <QtCharts/QLineSeries>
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
    alpha_ = makePlot(tr("alpha (motion share)"), tr("alpha"));
    ms_ = makePlot(tr("time per step"), tr("ms"));
    quality_ = makePlot(tr("scan-match quality"), tr("quality"));

    hist_ = makePlot(tr("weight histogram"), tr("particles"));
    hist_.x->setTitleText(tr("weight / largest weight"));
    hist_.x->setLabelFormat("%.1f");
    hist_.x->setRange(0.0, 1.0);
    hist_.y->setLabelFormat("%d");
    hist_.series->setPen(QPen(QColor(40, 110, 200), 2.0));

    auto* grid = new QGridLayout(this);
    grid->setContentsMargins(0, 0, 0, 0);
    grid->addWidget(n_eff_.view, 0, 0);
    grid->addWidget(hist_.view, 0, 1);
    grid->addWidget(alpha_.view, 0, 2);
    grid->addWidget(ms_.view, 1, 0);
    grid->addWidget(quality_.view, 1, 1);
    since_redraw_.start();
}

void PlotPanel::reset() {
    stats_.clear();
    for (Plot* p : {&n_eff_, &alpha_, &ms_, &quality_}) p->series->clear();
    threshold_series_->clear();
    hist_.series->clear();
    for (Plot* p : {&n_eff_, &alpha_, &ms_, &quality_}) p->x->setRange(0.0, 10.0);
}

void PlotPanel::setThreshold(double threshold) { threshold_ = threshold; }

void PlotPanel::addFrame(const Frame& frame, bool force) {
    stats_.resize(std::min(stats_.size(), frame.first_index));
    stats_.insert(stats_.end(), frame.new_stats.begin(), frame.new_stats.end());
    if (!force && since_redraw_.elapsed() < kRedrawMs) return;
    redraw(frame);
    since_redraw_.restart();
}

void PlotPanel::redraw(const Frame& frame) {
    struct Field {
        Plot* plot;
        double filter::StepStats::*member;
    };
    const Field fields[] = {{&n_eff_, &filter::StepStats::n_eff},
                            {&alpha_, &filter::StepStats::alpha_mean},
                            {&ms_, &filter::StepStats::ms},
                            {&quality_, &filter::StepStats::match_quality_mean}};
    const double x_max = std::max<double>(10.0, static_cast<double>(stats_.size()));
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
        if (pts.isEmpty())
            f.plot->y->setRange(0.0, 1.0);  // this filter does not report it
        else
            f.plot->y->setRange(lo, hi * 1.08);
    }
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
}

}  // namespace rbpf::gui
