#pragma once

// The map view: the best particle's grid, every particle coloured by weight, the best path,
// the odometry path, a ground-truth path, the current scan, and for the selected particle the
// scan-match region (E6, dashed cyan) and the proposal Gaussian (E7, orange). Over it: a scale bar,
// a legend of the colours, an optional metric grid, and zoom in / out / fit buttons. Wheel zooms
// about the cursor, left-drag pans, a click on a particle selects it. World units are metres (x
// right, y up).

#include "Frame.h"

#include <rbpf/core/Pose2.h>

#include <QColor>
#include <QPointF>
#include <QString>
#include <QWidget>

#include <cstdint>
#include <optional>
#include <vector>

class QToolButton;

namespace rbpf::gui {

class MapView : public QWidget {
    Q_OBJECT
   public:
    explicit MapView(QWidget* parent = nullptr);

    void setFrame(FramePtr frame);
    /// Ground truth already expressed in the map frame (empty: none drawn).
    void setReference(std::vector<TimedPose> reference);
    const std::vector<TimedPose>& reference() const { return reference_; }
    void setLayers(bool particles, bool best_path, bool odometry, bool reference, bool scan);
    /// A caption drawn at the top left (a comparison's "left: <filter>"); empty: none.
    void setCaption(const QString& caption);
    const QString& caption() const { return caption_; }
    /// A metric grid under the paths, its lines the scale bar's length apart.
    void setGrid(bool on);
    bool grid() const { return grid_; }
    /// The scale bar's length (m): 1, 2 or 5 times a power of ten, drawn 60-150 px long.
    double scaleBarMetres() const;

    /// Fits the map into the widget.
    void fit();
    /// Fits now and keeps fitting as the map grows (until the next zoom or pan).
    void setAutoFit() {
        auto_fit_ = true;
        fit();
    }
    void zoomBy(double factor);
    /// Shows world point (x, y) at the centre at `pixels_per_metre`; stops auto-fit.
    void centreOn(double x, double y, double pixels_per_metre);

    /// Shows what `other` shows: its centre and scale, or fitting when it fits (a comparison's
    /// second pane). Emits nothing.
    void followView(const MapView& other);
    QPointF centre() const { return centre_; }
    bool autoFit() const { return auto_fit_; }

    const FramePtr& frame() const { return frame_; }
    /// Paint events so far (the frame-rate counter).
    std::uint64_t paintCount() const { return paints_; }
    double scale() const { return scale_; }
    QPointF worldToScreen(double x, double y) const;
    QPointF screenToWorld(const QPointF& p) const;
    /// The current scan's valid end points in the map frame (metres), at the best pose.
    std::vector<QPointF> scanPoints() const;
    /// Index of the particle drawn within 8 px of `screen`, if any.
    std::optional<std::size_t> particleAt(const QPointF& screen) const;
    std::optional<std::size_t> selectedParticle() const { return selected_; }
    /// Selects particle `index` of the current frame (as a click on it does).
    void selectParticle(std::size_t index);
    /// No particle selected (a new run or log: its indices name other particles).
    void clearSelection();

    static inline const QColor kMatchRegionColour{0, 200, 220};
    static inline const QColor kGaussianColour{255, 110, 0};

   signals:
    void cursorMoved(double x, double y);
    /// The user zoomed or panned (wheel, drag, the zoom buttons, Fit).
    void viewMovedByUser();
    /// A click within a few pixels of a particle (the nearest), or -1 away from every one.
    void particleClicked(int index);

   protected:
    void paintEvent(QPaintEvent* event) override;
    void resizeEvent(QResizeEvent* event) override;
    void wheelEvent(QWheelEvent* event) override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;

   private:
    void drawPath(class QPainter& painter, const std::vector<TimedPose>& path,
                  const class QColor& colour) const;
    std::vector<TimedPose> odometryInMapFrame() const;
    void drawProposal(class QPainter& painter, const filter::ProposalView& proposal) const;
    /// The paths, the scan and the particles of the current snapshot.
    void drawLayers(class QPainter& painter) const;
    void drawGrid(class QPainter& painter) const;
    void drawScaleBar(class QPainter& painter) const;
    void drawLegend(class QPainter& painter) const;
    void placeButtons();

    FramePtr frame_;
    std::vector<TimedPose> reference_;
    double scale_ = 20.0;   ///< pixels per metre
    QPointF centre_;        ///< world point shown at the widget centre
    bool auto_fit_ = true;  ///< refit whenever the map grows, until the user zooms or pans
    bool show_particles_ = true, show_best_ = true, show_odometry_ = true;
    bool show_reference_ = true, show_scan_ = true;
    bool grid_ = false;
    QString caption_;
    QToolButton *zoom_in_ = nullptr, *zoom_out_ = nullptr, *zoom_fit_ = nullptr;
    std::optional<std::size_t> selected_;
    QPointF press_pos_, last_pos_;
    bool dragging_ = false, pressed_ = false;
    std::uint64_t paints_ = 0;
};

}  // namespace rbpf::gui
