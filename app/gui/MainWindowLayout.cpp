// The main window's widgets, menus and shortcuts (construction only; behaviour is in
// MainWindow.cpp).
#include "FilterPanel.h"
#include "MainWindow.h"
#include "MapView.h"
#include "PlotPanel.h"
#include "ScorePanel.h"
#include "WrappingLabel.h"

#include <QAction>
#include <QComboBox>
#include <QDockWidget>
#include <QFileDialog>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QInputDialog>
#include <QLabel>
#include <QMenuBar>
#include <QPlainTextEdit>
#include <QScrollArea>
#include <QSettings>
#include <QSlider>
#include <QToolButton>
#include <QVBoxLayout>

#include <algorithm>

namespace rbpf::gui {

namespace {
constexpr int kTextDockMinWidth = 200;  ///< pixels, the Scores and Compare docks' content
}  // namespace

void MainWindow::buildTransport() {
    // The timeline on a row of its own, the buttons, speed and step counter below it: in one
    // row they left the timeline a few pixels between the docks of a laptop-sized window.
    auto* bar = new QWidget(this);
    auto* rows = new QVBoxLayout(bar);
    rows->setContentsMargins(0, 0, 0, 0);
    auto* h = new QHBoxLayout;
    auto button = [&](const QString& text, auto slot) {
        auto* b = new QToolButton(bar);
        b->setText(text);
        connect(b, &QToolButton::clicked, this, slot);
        h->addWidget(b);
        return b;
    };
    button(tr("|<"), [this] { seekTo(0); });
    button(tr("<"), [this] { stepBack(); });
    button(tr("Play/Pause"), [this] { togglePlay(); });
    button(tr(">"), [this] { stepOnce(); });
    speed_ = new QComboBox(bar);
    speed_->setObjectName("speedCombo");
    const std::pair<const char*, double> speeds[] = {
        {"x0.1", 0.1}, {"x0.5", 0.5}, {"x1 (real time)", 1.0}, {"x2", 2.0},
        {"x5", 5.0},   {"x10", 10.0}, {"fastest", 0.0}};
    for (const auto& [label, f] : speeds) speed_->addItem(tr(label), f);
    speed_->setCurrentIndex(speed_->count() - 1);
    connect(speed_, qOverload<int>(&QComboBox::currentIndexChanged), this,
            [this](int i) { setSpeed(speed_->itemData(i).toDouble()); });
    h->addWidget(speed_);
    slider_ = new QSlider(Qt::Horizontal, bar);
    slider_->setObjectName("timeline");
    slider_->setRange(0, 0);
    slider_->setTracking(false);
    slider_->setMinimumWidth(160);
    connect(slider_, &QSlider::valueChanged, this, [this](int v) {
        if (static_cast<std::size_t>(v) != processedSteps()) seekTo(static_cast<std::size_t>(v));
    });
    rows->addWidget(slider_);
    rows->addLayout(h);
    h->addStretch(1);
    step_label_ = new QLabel(tr("no log"), bar);
    step_label_->setObjectName("stepLabel");
    step_label_->setMinimumWidth(220);
    h->addWidget(step_label_);
}

QScrollArea* MainWindow::scrollable(QWidget* content) {
    auto* area = new QScrollArea(this);
    area->setObjectName(content->objectName() + "Scroll");
    area->setWidgetResizable(true);
    area->setFrameShape(QFrame::NoFrame);
    area->setWidget(content);
    return area;
}

void MainWindow::buildDocks() {
    auto dock = [this](const QString& title, const QString& name, QWidget* w,
                       Qt::DockWidgetArea area) {
        auto* d = new QDockWidget(title, this);
        d->setObjectName(name);
        d->setWidget(w);
        addDockWidget(area, d);
        return d;
    };
    filter_panel_ = new FilterPanel(registry_, this);
    connect(filter_panel_, &FilterPanel::restartRequested, this, &MainWindow::restartSession);
    connect(filter_panel_, &FilterPanel::compareRequested, this, &MainWindow::startCompare);
    auto* fd = dock(tr("Filter"), "filterDock", filter_panel_, Qt::LeftDockWidgetArea);
    summary_ = new QPlainTextEdit(this);
    summary_->setReadOnly(true);
    summary_->setObjectName("summary");
    auto* sd = dock(tr("Log summary"), "summaryDock", summary_, Qt::LeftDockWidgetArea);
    tabifyDockWidget(fd, sd);
    fd->raise();
    // A particle's text runs to ten long lines: it scrolls in its dock rather than make the
    // docks, and with them the window, taller than the screen.
    inspector_ = new WrappingLabel(this);
    inspector_->setObjectName("inspector");
    dock(tr("Particle inspector"), "inspectorDock", scrollable(inspector_),
         Qt::RightDockWidgetArea);
    scores_ = new ScorePanel(this);
    dock(tr("Scores"), "scoreDock", scores_, Qt::RightDockWidgetArea);
    compare_label_ = new WrappingLabel(this);
    compare_label_->setObjectName("compareLabel");
    // Their text's height grows as their width shrinks (WrappingLabel): too narrow a column and
    // their lines would make the window taller.
    scores_->setMinimumWidth(kTextDockMinWidth);
    compare_label_->setMinimumWidth(kTextDockMinWidth);
    dock(tr("Compare"), "compareDock", compare_label_, Qt::RightDockWidgetArea);
    plots_ = new PlotPanel(this);
    connect(plots_, &PlotPanel::seekRequested, this, [this](std::size_t steps) { seekTo(steps); });
    dock(tr("Plots"), "plotDock", scrollable(plots_), Qt::BottomDockWidgetArea);
    clearInspector();  // their texts before any run
    stopCompare();
}

void MainWindow::buildActions() {
    QMenu* file = menuBar()->addMenu(tr("&File"));
    file->addAction(
        tr("&Open log..."), this,
        [this] {
            QSettings s;
            const QString dir = options_.use_settings ? s.value("lastDir").toString() : QString();
            const QString path = QFileDialog::getOpenFileName(
                this, tr("Open log"), dir,
                tr("Logs (*.rawlog *.rawlog.gz *.log *.clf *.clf.gz *.log.gz *.gz);;All files (*)"),
                nullptr, QFileDialog::DontUseNativeDialog);
            if (!path.isEmpty()) openLog(path);
        },
        QKeySequence::Open);
    recent_menu_ = file->addMenu(tr("Open &recent"));
    recent_menu_->setObjectName("recentMenu");
    file->addSeparator();
    file->addAction(tr("Open session..."), this, [this] {
        const QString path =
            QFileDialog::getOpenFileName(this, tr("Open session"), exportFolder(),
                                         tr("Sessions (*.rbpf-session);;All files (*)"), nullptr,
                                         QFileDialog::DontUseNativeDialog);
        if (!path.isEmpty()) openSession(path);
    });
    file->addAction(
        tr("&Save session..."), this,
        [this] {
            const QString p = askSavePath(tr("Save session"), tr("Sessions (*.rbpf-session)"),
                                          "run.rbpf-session");
            if (!p.isEmpty()) saveSession(p);
        },
        QKeySequence::Save);
    file->addSeparator();
    file->addAction(tr("Load reference trajectory..."), this, [this] {
        const QString p = QFileDialog::getOpenFileName(
            this, tr("Reference trajectory"), QFileInfo(log_path_).path(),
            tr("Trajectories (*.txt);;All files (*)"), nullptr, QFileDialog::DontUseNativeDialog);
        if (!p.isEmpty()) loadReference(p);
    });
    file->addAction(tr("Load relations..."), this, [this] {
        const QString p =
            QFileDialog::getOpenFileName(this, tr("Relations"), QFileInfo(log_path_).path(),
                                         tr("Relations (*.relations);;All files (*)"), nullptr,
                                         QFileDialog::DontUseNativeDialog);
        if (!p.isEmpty()) loadRelations(p);
    });
    file->addSeparator();
    file->addAction(
        tr("Export map PNG..."), this,
        [this] {
            const QString p = askSavePath(tr("Export map PNG"), tr("PNG (*.png)"), "map.png");
            if (!p.isEmpty()) exportMapPng(p);
        },
        QKeySequence(tr("Ctrl+E")));
    file->addAction(tr("Export map PGM + YAML..."), this, [this] {
        const QString p = askSavePath(tr("Export map PGM"), tr("PGM (*.pgm)"), "map.pgm");
        if (!p.isEmpty()) exportMapPgmYaml(p);
    });
    file->addAction(
        tr("Export trajectory..."), this,
        [this] {
            const QString p =
                askSavePath(tr("Export trajectory"), tr("Text (*.txt)"), "trajectory.txt");
            if (!p.isEmpty()) exportTrajectory(p);
        },
        QKeySequence(tr("Ctrl+Shift+T")));  // Ctrl+T is Live > Stop live session
    file->addAction(
        tr("Export screenshot..."), this,
        [this] {
            const QString p = askSavePath(tr("Screenshot"), tr("PNG (*.png)"), "screenshot.png");
            if (!p.isEmpty()) exportScreenshot(p);
        },
        QKeySequence(tr("Ctrl+Shift+S")));
    file->addSeparator();
    file->addAction(tr("&Quit"), this, &QWidget::close, QKeySequence::Quit);

    QMenu* run = menuBar()->addMenu(tr("&Run"));
    play_action_ =
        run->addAction(tr("Play"), this, &MainWindow::togglePlay, QKeySequence(Qt::Key_Space));
    run->addAction(tr("Step"), this, &MainWindow::stepOnce, QKeySequence(Qt::Key_Right));
    run->addAction(tr("Step back"), this, &MainWindow::stepBack, QKeySequence(Qt::Key_Left));
    run->addAction(
        tr("Back 50 steps"), this,
        [this] { seekTo(processedSteps() > 50 ? processedSteps() - 50 : 0); },
        QKeySequence(Qt::SHIFT | Qt::Key_Left));
    run->addAction(
        tr("Go to start"), this, [this] { seekTo(0); }, QKeySequence(Qt::Key_Home));
    run->addAction(
        tr("Run to step..."), this,
        [this] {
            bool ok = false;
            const int k =
                QInputDialog::getInt(this, tr("Run to step"),
                                     tr("Steps processed (0 to %1):")
                                         .arg(std::max<int>(1, static_cast<int>(total_scans_))),
                                     static_cast<int>(processedSteps()), 0,
                                     std::max<int>(1, static_cast<int>(total_scans_)), 1, &ok);
            if (ok) runTo(static_cast<std::size_t>(k));
        },
        QKeySequence(tr("Ctrl+G")));
    run->addAction(tr("Restart with filter settings"), this, &MainWindow::restartSession,
                   QKeySequence(tr("Ctrl+R")));
    run->addAction(tr("Compare with second filter"), this, &MainWindow::startCompare);
    run->addAction(
        tr("Faster"), this,
        [this] {
            speed_->setCurrentIndex(std::min(speed_->currentIndex() + 1, speed_->count() - 1));
        },
        QKeySequence(Qt::Key_Plus));
    run->addAction(
        tr("Slower"), this,
        [this] { speed_->setCurrentIndex(std::max(speed_->currentIndex() - 1, 0)); },
        QKeySequence(Qt::Key_Minus));
    for (QAction* a : run->actions()) a->setShortcutContext(Qt::WindowShortcut);

    QMenu* view = menuBar()->addMenu(tr("&View"));
    view->addAction(
        tr("Fit map"), this,
        [this] {
            map_view_->setAutoFit();
            if (compare_view_) compare_view_->setAutoFit();
        },
        QKeySequence(Qt::Key_F));
    view->addAction(
        tr("Zoom in"), this, [this] { map_view_->zoomBy(1.25); }, QKeySequence::ZoomIn);
    view->addAction(
        tr("Zoom out"), this, [this] { map_view_->zoomBy(0.8); }, QKeySequence::ZoomOut);
    view->addSeparator();
    QList<QAction*> layers;
    for (const QString& name : {tr("Particles"), tr("Best path"), tr("Odometry path"),
                                tr("Ground truth"), tr("Current scan")}) {
        QAction* a = view->addAction(name);
        a->setCheckable(true);
        a->setChecked(true);
        layers << a;
    }
    for (QAction* a : layers) {
        connect(a, &QAction::toggled, this, [this, layers] {
            for (MapView* v : {map_view_, compare_view_}) {
                if (v)
                    v->setLayers(layers[0]->isChecked(), layers[1]->isChecked(),
                                 layers[2]->isChecked(), layers[3]->isChecked(),
                                 layers[4]->isChecked());
            }
        });
    }
    QAction* grid = view->addAction(tr("Metric grid"));
    grid->setObjectName("metricGrid");
    grid->setCheckable(true);
    connect(grid, &QAction::toggled, this, [this](bool on) {
        for (MapView* v : {map_view_, compare_view_})
            if (v) v->setGrid(on);
    });
    view->addSeparator();
    for (QDockWidget* d : findChildren<QDockWidget*>()) view->addAction(d->toggleViewAction());
}

}  // namespace rbpf::gui
