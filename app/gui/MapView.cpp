#include "MapView.h"

#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>
#include <QToolButton>
#include <QWheelEvent>

#include <algorithm>
#include <cmath>
#include <limits>

namespace rbpf::gui {

namespace {
/// Blue (lightest weight) to red (heaviest), by weight relative to the largest.
QColor weightColour(double relative) {
    const double t = std::clamp(relative, 0.0, 1.0);
    return QColor::fromHsvF((1.0 - t) * 240.0 / 360.0, 0.9, 0.95);
}
const QColor kBestPathColour(30, 90, 230);
const QColor kOdometryColour(230, 140, 20);
const QColor kReferenceColour(20, 160, 20);
const QColor kScanColour(230, 30, 200);
}  // namespace

MapView::MapView(QWidget* parent) : QWidget(parent) {
    setMouseTracking(true);
    setMinimumSize(240, 180);  // two side by side (a comparison) still fit a laptop-sized window
    setAutoFillBackground(false);
    setFocusPolicy(Qt::ClickFocus);
    const auto button = [this](const char* name, const QString& text, const QString& tip) {
        auto* b = new QToolButton(this);
        b->setObjectName(name);
        b->setText(text);
        b->setToolTip(tip);
        b->setFixedSize(26, 26);
        b->setAutoRaise(false);
        return b;
    };
    zoom_in_ = button("zoomIn", "+", tr("Zoom in"));
    zoom_out_ = button("zoomOut", QString::fromUtf8("\u2212"), tr("Zoom out"));
    zoom_fit_ = button("zoomFit", tr("Fit"), tr("Fit the map, and follow it as it grows"));
    zoom_fit_->setFixedSize(34, 26);
    connect(zoom_in_, &QToolButton::clicked, this, [this] {
        auto_fit_ = false;
        zoomBy(1.25);
        emit viewMovedByUser();
    });
    connect(zoom_out_, &QToolButton::clicked, this, [this] {
        auto_fit_ = false;
        zoomBy(0.8);
        emit viewMovedByUser();
    });
    connect(zoom_fit_, &QToolButton::clicked, this, [this] {
        setAutoFit();
        emit viewMovedByUser();
    });
    placeButtons();
}

void MapView::placeButtons() {
    const int y = 6;
    int x = width() - 6 - zoom_fit_->width();
    zoom_fit_->move(x, y);
    x -= 4 + zoom_out_->width();
    zoom_out_->move(x, y);
    x -= 4 + zoom_in_->width();
    zoom_in_->move(x, y);
}

void MapView::setCaption(const QString& caption) {
    if (caption == caption_) return;
    caption_ = caption;
    update();
}

void MapView::setGrid(bool on) {
    grid_ = on;
    update();
}

double MapView::scaleBarMetres() const {
    // About 100 px of the map, rounded down to 1, 2 or 5 times a power of ten (60-150 px).
    const double m = 100.0 / scale_;
    const double p = std::pow(10.0, std::floor(std::log10(m)));
    const double f = m / p;
    return (f < 1.5 ? 1.0 : f < 3.5 ? 2.0 : f < 7.5 ? 5.0 : 10.0) * p;
}

void MapView::drawGrid(QPainter& painter) const {
    const double step = scaleBarMetres();
    const QPointF w0 = screenToWorld(QPointF(0, height())), w1 = screenToWorld(QPointF(width(), 0));
    painter.setPen(QPen(QColor(70, 130, 200, 120), 1.0));
    for (double x = std::floor(w0.x() / step) * step; x <= w1.x(); x += step) {
        const double sx = worldToScreen(x, 0.0).x();
        painter.drawLine(QPointF(sx, 0.0), QPointF(sx, height()));
    }
    for (double y = std::floor(w0.y() / step) * step; y <= w1.y(); y += step) {
        const double sy = worldToScreen(0.0, y).y();
        painter.drawLine(QPointF(0.0, sy), QPointF(width(), sy));
    }
}

void MapView::drawScaleBar(QPainter& painter) const {
    const double metres = scaleBarMetres();
    const double px = metres * scale_;
    const QPointF a(12.0, height() - 14.0), b(12.0 + px, height() - 14.0);
    const QString label =
        metres >= 1.0 ? QString("%1 m").arg(metres) : QString("%1 cm").arg(metres * 100.0);
    painter.setPen(QPen(Qt::black, 5.0, Qt::SolidLine, Qt::FlatCap));
    painter.drawLine(a, b);
    painter.setPen(QPen(Qt::white, 3.0, Qt::SolidLine, Qt::FlatCap));
    painter.drawLine(a, b);
    // White on a dark outline: readable over the dark background and over light map alike.
    const QPointF at(a.x(), a.y() - 6.0);
    painter.setPen(Qt::black);
    for (const QPointF d : {QPointF(-1, 0), QPointF(1, 0), QPointF(0, -1), QPointF(0, 1)})
        painter.drawText(at + d, label);
    painter.setPen(Qt::white);
    painter.drawText(at, label);
}

void MapView::drawLegend(QPainter& painter) const {
    if (width() < 520) return;  // a narrow view (a comparison's pane) keeps its map clear
    struct Entry {
        QString name;
        QColor colour;
        bool shown;
    };
    const Entry entries[] = {
        {tr("best path"), kBestPathColour, show_best_},
        {tr("odometry"), kOdometryColour, show_odometry_},
        {tr("ground truth"), kReferenceColour, show_reference_ && !reference_.empty()},
        {tr("scan"), kScanColour, show_scan_}};
    const QFontMetrics fm(painter.font());
    const int line = fm.height() + 2;
    int rows = show_particles_ ? 1 : 0;
    for (const Entry& e : entries) rows += e.shown;
    if (rows == 0) return;
    int text_w = show_particles_ ? fm.horizontalAdvance(tr("particles, light to heavy")) : 0;
    for (const Entry& e : entries)
        if (e.shown) text_w = std::max(text_w, fm.horizontalAdvance(e.name));
    const int w = text_w + 46, h = rows * line + 8;
    const QRect box(width() - w - 8, height() - h - 8, w, h);
    painter.setPen(Qt::NoPen);
    painter.setBrush(QColor(0, 0, 0, 150));
    painter.drawRoundedRect(box, 4, 4);
    int y = box.top() + 4;
    for (const Entry& e : entries) {
        if (!e.shown) continue;
        painter.setPen(QPen(e.colour, 3.0));
        painter.drawLine(box.left() + 8, y + line / 2, box.left() + 30, y + line / 2);
        painter.setPen(Qt::white);
        painter.drawText(box.left() + 38, y + fm.ascent() + 1, e.name);
        y += line;
    }
    if (show_particles_) {
        for (int i = 0; i < 5; ++i) {
            painter.setPen(QPen(Qt::black, 0.8));
            painter.setBrush(weightColour(i / 4.0));
            painter.drawEllipse(QPointF(box.left() + 10 + i * 5.0, y + line / 2.0), 2.5, 2.5);
        }
        painter.setPen(Qt::white);
        painter.drawText(box.left() + 38, y + fm.ascent() + 1, tr("particles, light to heavy"));
    }
}

void MapView::setFrame(FramePtr frame) {
    const QSize old_size = frame_ ? frame_->map_image.size() : QSize();
    frame_ = std::move(frame);
    // Follow the growing map until the user zooms or pans.
    if (auto_fit_ && frame_ && !frame_->map_image.isNull() && frame_->map_image.size() != old_size)
        fit();
    update();
}

void MapView::setReference(std::vector<TimedPose> reference) {
    reference_ = std::move(reference);
    update();
}

void MapView::setLayers(bool particles, bool best_path, bool odometry, bool reference, bool scan) {
    show_particles_ = particles;
    show_best_ = best_path;
    show_odometry_ = odometry;
    show_reference_ = reference;
    show_scan_ = scan;
    update();
}

QPointF MapView::worldToScreen(double x, double y) const {
    return {width() / 2.0 + (x - centre_.x()) * scale_,
            height() / 2.0 - (y - centre_.y()) * scale_};
}

QPointF MapView::screenToWorld(const QPointF& p) const {
    return {centre_.x() + (p.x() - width() / 2.0) / scale_,
            centre_.y() - (p.y() - height() / 2.0) / scale_};
}

void MapView::fit() {
    double x0 = -5, x1 = 5, y0 = -5, y1 = 5;
    if (frame_ && !frame_->map_image.isNull()) {
        x0 = frame_->map_x_min;
        y1 = frame_->map_y_max;
        x1 = x0 + frame_->map_image.width() * frame_->map_resolution;
        y0 = y1 - frame_->map_image.height() * frame_->map_resolution;
    }
    centre_ = {(x0 + x1) / 2.0, (y0 + y1) / 2.0};
    const double sx = width() / std::max(1e-6, x1 - x0);
    const double sy = height() / std::max(1e-6, y1 - y0);
    scale_ = std::clamp(0.95 * std::min(sx, sy), 0.05, 2000.0);
    update();
}

void MapView::followView(const MapView& other) {
    if (other.auto_fit_) {
        setAutoFit();
        return;
    }
    auto_fit_ = false;
    centre_ = other.centre_;
    scale_ = other.scale_;
    update();
}

void MapView::zoomBy(double factor) {
    scale_ = std::clamp(scale_ * factor, 0.05, 2000.0);
    update();
}

void MapView::centreOn(double x, double y, double pixels_per_metre) {
    auto_fit_ = false;
    centre_ = {x, y};
    scale_ = std::clamp(pixels_per_metre, 0.05, 2000.0);
    update();
}

std::vector<TimedPose> MapView::odometryInMapFrame() const {
    // Odometry lives in its own frame: anchor its first pose on the best path's first pose
    // so both start together and drift shows as divergence.
    std::vector<TimedPose> out;
    if (!frame_ || !frame_->snapshot) return out;
    const auto& odo = frame_->snapshot->odometry;
    const auto& best = frame_->snapshot->best_path;
    if (odo.empty() || best.empty()) return out;
    out.reserve(odo.size());
    for (const auto& p : odo) {
        out.push_back({p.t, best.front().pose.oplus(p.pose.ominus(odo.front().pose))});
    }
    return out;
}

void MapView::drawPath(QPainter& painter, const std::vector<TimedPose>& path,
                       const QColor& colour) const {
    if (path.size() < 2) return;
    QPainterPath pp;
    pp.moveTo(worldToScreen(path.front().pose.x, path.front().pose.y));
    for (std::size_t i = 1; i < path.size(); ++i) {
        pp.lineTo(worldToScreen(path[i].pose.x, path[i].pose.y));
    }
    painter.setPen(QPen(colour, 1.6));
    painter.setBrush(Qt::NoBrush);
    painter.drawPath(pp);
}

void MapView::drawProposal(QPainter& painter, const filter::ProposalView& q) const {
    painter.setBrush(Qt::NoBrush);
    const auto heading = [&](const Pose2& at, double angle, double length_px) {
        const QPointF c = worldToScreen(at.x, at.y);
        painter.drawLine(c, c + QPointF(std::cos(angle), -std::sin(angle)) * length_px);
    };
    if (q.has_match) {
        // The K grid of E6 around the match x_hat: +-R_l in x and y, +-R_a in heading.
        painter.setPen(QPen(kMatchRegionColour, 1.5, Qt::DashLine));
        const double r = q.region_linear;
        painter.drawRect(QRectF(worldToScreen(q.match.x - r, q.match.y + r),
                                worldToScreen(q.match.x + r, q.match.y - r)));
        const double len = std::max(12.0, 2.0 * r * scale_);
        heading(q.match, q.match.theta - q.region_angular, len);
        heading(q.match, q.match.theta + q.region_angular, len);
    }
    if (q.has_gaussian) {
        // E7: the 2-sigma ellipse of Sigma's (x, y) block at mu, and mu's heading +- 2 sigma.
        const double a = q.cov[0], b = q.cov[1], d = q.cov[4];
        const double mid = 0.5 * (a + d), half = std::hypot(0.5 * (a - d), b);
        const double major = 2.0 * std::sqrt(std::max(0.0, mid + half)) * scale_;
        const double minor = 2.0 * std::sqrt(std::max(0.0, mid - half)) * scale_;
        const double angle = 0.5 * std::atan2(2.0 * b, a - d);
        painter.setPen(QPen(kGaussianColour, 1.8));
        painter.save();
        painter.translate(worldToScreen(q.mean.x, q.mean.y));
        painter.rotate(-angle * 180.0 / M_PI);  // screen y points down
        painter.drawEllipse(QPointF(0.0, 0.0), std::max(major, 1.5), std::max(minor, 1.5));
        painter.restore();
        const double st = 2.0 * std::sqrt(std::max(0.0, q.cov[8]));
        const double len = std::max(16.0, 2.5 * major);
        heading(q.mean, q.mean.theta, len);
        painter.setPen(QPen(kGaussianColour, 1.0, Qt::DotLine));
        heading(q.mean, q.mean.theta - st, len);
        heading(q.mean, q.mean.theta + st, len);
    }
}

void MapView::paintEvent(QPaintEvent*) {
    ++paints_;
    QPainter painter(this);
    painter.fillRect(rect(), QColor(60, 60, 66));
    if (!frame_) {
        painter.setPen(Qt::white);
        painter.drawText(rect(), Qt::AlignCenter, tr("Open a log (File > Open, or drop a file)"));
        return;
    }
    if (!frame_->map_image.isNull()) {
        // Draw only the part of the image that is on screen: scaling the whole grid into a
        // huge rectangle at high zoom costs far more than the filter step itself.
        const QImage& img = frame_->map_image;
        const double res = frame_->map_resolution;
        const QPointF tl = worldToScreen(frame_->map_x_min, frame_->map_y_max);
        const double px = res * scale_;  // screen pixels per cell
        const double c0 = std::clamp(std::floor(-tl.x() / px), 0.0, double(img.width()));
        const double r0 = std::clamp(std::floor(-tl.y() / px), 0.0, double(img.height()));
        const double c1 = std::clamp(std::ceil((width() - tl.x()) / px), 0.0, double(img.width()));
        const double r1 =
            std::clamp(std::ceil((height() - tl.y()) / px), 0.0, double(img.height()));
        if (c1 > c0 && r1 > r0) {
            const QRectF source(c0, r0, c1 - c0, r1 - r0);
            const QRectF target(tl.x() + c0 * px, tl.y() + r0 * px, (c1 - c0) * px, (r1 - r0) * px);
            painter.setRenderHint(QPainter::SmoothPixmapTransform, px < 1.0);
            painter.drawImage(target, img, source);
        }
    }
    if (grid_) drawGrid(painter);
    painter.setRenderHint(QPainter::Antialiasing, true);
    const auto& snap = frame_->snapshot;
    if (snap) drawLayers(painter);
    drawScaleBar(painter);
    drawLegend(painter);
    if (!caption_.isEmpty()) {
        QFont bold = painter.font();
        bold.setBold(true);
        painter.setFont(bold);
        const QRect box(8, 8, QFontMetrics(bold).horizontalAdvance(caption_) + 16,
                        QFontMetrics(bold).height() + 8);
        painter.setPen(Qt::NoPen);
        painter.setBrush(QColor(0, 0, 0, 150));
        painter.drawRoundedRect(box, 4, 4);
        painter.setPen(Qt::white);
        painter.drawText(box, Qt::AlignCenter, caption_);
    }
}

void MapView::drawLayers(QPainter& painter) const {
    const auto& snap = frame_->snapshot;
    if (show_reference_ && !reference_.empty()) {
        // Ground truth up to the current scan time, so it reads against the best path.
        std::vector<TimedPose> upto;
        for (const auto& p : reference_)
            if (p.t <= snap->timestamp + 1e-6) upto.push_back(p);
        drawPath(painter, upto, kReferenceColour);
    }
    if (show_odometry_) drawPath(painter, odometryInMapFrame(), kOdometryColour);
    if (show_best_) drawPath(painter, snap->best_path, kBestPathColour);

    Pose2 best_pose;
    const bool have_best = snap->best_index < snap->particles.size();
    if (have_best)
        best_pose = snap->particles[snap->best_index].pose;
    else if (!snap->best_path.empty())
        best_pose = snap->best_path.back().pose;

    if (show_scan_) {
        painter.setPen(Qt::NoPen);
        painter.setBrush(kScanColour);
        for (const QPointF& w : scanPoints())
            painter.drawEllipse(worldToScreen(w.x(), w.y()), 1.5, 1.5);
    }

    if (show_particles_) {
        double w_max = 0.0;
        for (const auto& p : snap->particles) w_max = std::max(w_max, p.weight);
        for (std::size_t i = 0; i < snap->particles.size(); ++i) {
            const auto& p = snap->particles[i];
            const QPointF c = worldToScreen(p.pose.x, p.pose.y);
            const QColor colour = weightColour(w_max > 0 ? p.weight / w_max : 0.0);
            const QPointF tip = c + QPointF(std::cos(p.pose.theta), -std::sin(p.pose.theta)) * 9.0;
            painter.setPen(QPen(colour, 1.5));
            painter.drawLine(c, tip);
            painter.setBrush(colour);
            painter.setPen(QPen(Qt::black, 0.8));
            painter.drawEllipse(c, 3.2, 3.2);
        }
        if (selected_ && *selected_ < snap->particles.size()) {
            const auto& p = snap->particles[*selected_];
            painter.setBrush(Qt::NoBrush);
            painter.setPen(QPen(Qt::yellow, 2.0));
            painter.drawEllipse(worldToScreen(p.pose.x, p.pose.y), 8.0, 8.0);
            drawProposal(painter, p.proposal);
        }
    }
    if (have_best) {
        painter.setBrush(Qt::NoBrush);
        painter.setPen(QPen(kBestPathColour, 2.0));
        painter.drawEllipse(worldToScreen(best_pose.x, best_pose.y), 6.0, 6.0);
    }
}

void MapView::selectParticle(std::size_t index) {
    selected_ = index;
    emit particleClicked(static_cast<int>(index));
    update();
}

void MapView::clearSelection() {
    selected_.reset();
    update();
}

void MapView::resizeEvent(QResizeEvent*) {
    placeButtons();
    if (auto_fit_ && frame_ && !frame_->map_image.isNull()) fit();
}

std::vector<QPointF> MapView::scanPoints() const {
    std::vector<QPointF> out;
    if (!frame_ || !frame_->step || !frame_->snapshot) return out;
    const auto& snap = *frame_->snapshot;
    Pose2 robot;
    if (snap.best_index < snap.particles.size())
        robot = snap.particles[snap.best_index].pose;
    else if (!snap.best_path.empty())
        robot = snap.best_path.back().pose;
    else
        return out;
    const io::Scan& scan = frame_->step->scan;
    const Pose2 sensor = robot.oplus(scan.sensor_pose);
    out.reserve(scan.size());
    for (std::size_t k = 0; k < scan.size(); ++k) {
        if (!scan.valid[k]) continue;
        const double a = scan.angle(k), r = scan.ranges[k];
        const Pose2 hit = sensor.oplus(Pose2{r * std::cos(a), r * std::sin(a), 0.0});
        out.emplace_back(hit.x, hit.y);
    }
    return out;
}

std::optional<std::size_t> MapView::particleAt(const QPointF& screen) const {
    if (!frame_ || !frame_->snapshot) return std::nullopt;
    std::optional<std::size_t> best;
    double best_d2 = 8.0 * 8.0;
    const auto& ps = frame_->snapshot->particles;
    for (std::size_t i = 0; i < ps.size(); ++i) {
        const QPointF d = worldToScreen(ps[i].pose.x, ps[i].pose.y) - screen;
        const double d2 = d.x() * d.x() + d.y() * d.y();
        if (d2 <= best_d2) {
            best_d2 = d2;
            best = i;
        }
    }
    return best;
}

void MapView::wheelEvent(QWheelEvent* event) {
    // Zoom about the cursor: the world point under it stays put.
    const QPointF pos = event->position();
    const QPointF before = screenToWorld(pos);
    auto_fit_ = false;
    zoomBy(std::pow(1.0015, event->angleDelta().y()));
    const QPointF after = screenToWorld(pos);
    centre_ += before - after;
    update();
    emit viewMovedByUser();
    event->accept();
}

void MapView::mousePressEvent(QMouseEvent* event) {
    if (event->button() != Qt::LeftButton) return;
    pressed_ = true;
    dragging_ = false;
    press_pos_ = last_pos_ = event->pos();
}

void MapView::mouseMoveEvent(QMouseEvent* event) {
    const QPointF w = screenToWorld(event->pos());
    emit cursorMoved(w.x(), w.y());
    if (!pressed_) return;
    if (!dragging_ && (event->pos() - press_pos_).manhattanLength() > 4) dragging_ = true;
    if (dragging_) {
        auto_fit_ = false;
        const QPointF d = QPointF(event->pos()) - last_pos_;
        centre_ += QPointF(-d.x() / scale_, d.y() / scale_);
        last_pos_ = event->pos();
        update();
        emit viewMovedByUser();
    }
}

void MapView::mouseReleaseEvent(QMouseEvent* event) {
    if (event->button() != Qt::LeftButton || !pressed_) return;
    pressed_ = false;
    if (!dragging_) {
        selected_ = particleAt(event->pos());
        // -1: a click away from every particle (the inspector lets go of the one it showed).
        emit particleClicked(selected_ ? static_cast<int>(*selected_) : -1);
        update();
    }
    dragging_ = false;
}

}  // namespace rbpf::gui
