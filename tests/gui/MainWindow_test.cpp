// End-to-end tests of the main window on the radish logs: open, step, seek back through a
// checkpoint, switch filter, export, error dialogs, frame rate, compare.
#include "MainWindow.h"
#include "FilterPanel.h"
#include "GuiTestSupport.h"
#include "LargeLogs.h"
#include "MapView.h"
#include "PlotPanel.h"
#include "ScorePanel.h"
#include "TimingSlack.h"

#include <rbpf/map/GridCells.h>

#include <QAction>
#include <QComboBox>
#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QFileInfo>
#include <QImage>
#include <QLabel>
#include <QMessageBox>
#include <QMouseEvent>
#include <QSignalSpy>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QTimer>
#include <QToolButton>
#include <QtCharts/QChart>
#include <QtCharts/QChartView>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

using namespace rbpf;
using namespace rbpf::gui;

namespace {

MainWindowOptions testOptions() {
    MainWindowOptions o;
    o.plugin_paths = {RBPF_PLUGIN_DIR};
    o.use_settings = false;
    o.checkpoint_every = 4;  // seeking to 5 restores the checkpoint at 4 and replays one Step
    return o;
}

class MainWindowTest : public ::testing::Test {
   protected:
    void SetUp() override {
        test::app();
        window_ = std::make_unique<MainWindow>(testOptions());
        window_->resize(1500, 950);
        window_->show();
        ASSERT_TRUE(QTest::qWaitForWindowExposed(window_.get()));
    }
    void TearDown() override {
        for (QMessageBox* box : window_->findChildren<QMessageBox*>()) box->close();
        window_.reset();
    }
    /// Opens `path` and waits for the first frame (0 Steps processed).
    void open(const QString& path) {
        window_->openLog(path);
        ASSERT_TRUE(test::waitFor([&] { return window_->lastFrame() != nullptr; }, 60000))
            << path.toStdString();
        EXPECT_EQ(window_->processedSteps(), 0u);
    }
    void stepTo(std::size_t n) {
        while (window_->processedSteps() < n) {
            const std::size_t before = window_->processedSteps();
            window_->stepOnce();
            ASSERT_TRUE(test::waitFor([&] { return window_->processedSteps() == before + 1; }))
                << "stuck at step " << before;
        }
    }
    /// Plays for `ms` of wall time, pauses, and waits until the window has stopped.
    void playFor(int ms) {
        window_->play();
        QTest::qWait(ms);
        window_->pause();
        ASSERT_TRUE(test::waitFor(
            [&] { return !window_->isPlaying() && !window_->lastFrame()->playing; }, 10000));
    }
    std::unique_ptr<MainWindow> window_;
};

QMessageBox* visibleErrorBox(QWidget* w) {
    for (QMessageBox* box : w->findChildren<QMessageBox*>())
        if (box->isVisible()) return box;
    return nullptr;
}

}  // namespace

TEST_F(MainWindowTest, OpenStepAndSeekBack) {
    open(test::dataset("aces.clf.gz"));
    EXPECT_TRUE(window_->summaryText().contains("scans")) << window_->summaryText().toStdString();
    EXPECT_TRUE(window_->scorePanel()->hasReference());  // aces.ref.txt next to the log
    EXPECT_TRUE(window_->windowTitle().contains("aces.clf.gz"));
    const QStringList recent = window_->recentFiles();
    ASSERT_FALSE(recent.isEmpty());
    EXPECT_TRUE(recent.front().endsWith("radish/aces.clf.gz")) << recent.front().toStdString();

    stepTo(5);
    const FramePtr at5 = window_->lastFrame();
    ASSERT_TRUE(at5 && at5->snapshot);
    stepTo(10);
    EXPECT_EQ(window_->processedSteps(), 10u);
    EXPECT_EQ(window_->lastFrame()->snapshot->step, 10u);
    const FramePtr shown = window_->mapView()->frame();
    ASSERT_TRUE(shown);
    EXPECT_FALSE(shown->map_image.isNull());
    EXPECT_GT(shown->map_image.width(), 10);
    EXPECT_EQ(window_->plotPanel()->stats().size(), 10u);
    test::screenshot(window_.get(), "main_window_aces_step10");

    window_->seekTo(5);
    // Until the seek is done the status bar says it is under way, not the old step.
    auto* status = window_->findChild<QLabel*>("runStatus");
    ASSERT_NE(status, nullptr);
    EXPECT_TRUE(status->text().contains("seeking to step 5")) << status->text().toStdString();
    ASSERT_TRUE(test::waitFor([&] { return window_->processedSteps() == 5; }));
    ASSERT_TRUE(test::waitFor([&] { return status->text().contains("step 5   particles"); }))
        << status->text().toStdString();
    const FramePtr back = window_->lastFrame();
    ASSERT_TRUE(back && back->snapshot);
    EXPECT_NE(back.get(), at5.get());  // a new frame, rebuilt from the checkpoint at 4
    EXPECT_EQ(back->snapshot->step, 5u);
    ASSERT_EQ(back->snapshot->particles.size(), at5->snapshot->particles.size());
    for (std::size_t i = 0; i < back->snapshot->particles.size(); ++i) {
        const auto& a = at5->snapshot->particles[i];
        const auto& b = back->snapshot->particles[i];
        EXPECT_EQ(a.pose.x, b.pose.x) << "particle " << i;
        EXPECT_EQ(a.pose.y, b.pose.y) << "particle " << i;
        EXPECT_EQ(a.pose.theta, b.pose.theta) << "particle " << i;
        EXPECT_EQ(a.weight, b.weight) << "particle " << i;
    }
    ASSERT_EQ(back->snapshot->best_path.size(), at5->snapshot->best_path.size());
    EXPECT_EQ(back->map_image, at5->map_image);
    EXPECT_EQ(window_->plotPanel()->stats().size(), 5u);  // plots truncated to the seek

    // Keyboard: Right steps, Left seeks one step back. Xvfb has no window manager to make the
    // window active, so the actions bound to those keys are triggered directly.
    const auto triggerKey = [&](int key) {
        for (QAction* a : window_->findChildren<QAction*>()) {
            if (a->shortcut() == QKeySequence(key)) {
                a->trigger();
                return true;
            }
        }
        return false;
    };
    ASSERT_TRUE(triggerKey(Qt::Key_Right));
    ASSERT_TRUE(test::waitFor([&] { return window_->processedSteps() == 6; }, 10000));
    ASSERT_TRUE(triggerKey(Qt::Key_Left));
    ASSERT_TRUE(test::waitFor([&] { return window_->processedSteps() == 5; }, 10000));
    ASSERT_TRUE(triggerKey(Qt::Key_Space));  // play ...
    ASSERT_TRUE(test::waitFor([&] { return window_->isPlaying(); }, 10000));
    ASSERT_TRUE(triggerKey(Qt::Key_Space));  // ... and pause
    ASSERT_TRUE(test::waitFor(
        [&] { return !window_->isPlaying() && !window_->lastFrame()->playing; }, 10000));

    // Back to 5, then forward to 10 again: replayed Steps give the same map as the first time.
    window_->seekTo(5);
    ASSERT_TRUE(test::waitFor([&] { return window_->processedSteps() == 5; }));
    window_->runTo(10);
    ASSERT_TRUE(
        test::waitFor([&] { return window_->processedSteps() == 10 && !window_->isPlaying(); }));
    EXPECT_EQ(window_->lastFrame()->map_image, shown->map_image);
}

TEST_F(MainWindowTest, SwitchFilter) {
    // A new window (no settings) starts on the paper's filter; switch to the basic RBPF.
    ASSERT_TRUE(window_->registry().contains(run::kDefaultFilter));
    EXPECT_EQ(window_->filterPanel()->filterName().toStdString(), run::kDefaultFilter);
    const std::string other = "basic";
    open(test::dataset("aces.clf.gz"));
    stepTo(3);
    // The filter's own figures, by name: annealed-ga's two per-step means are plotted first.
    PlotPanel* plots = window_->plotPanel();
    EXPECT_TRUE(plots->diagnosticNames().contains("alpha_mean"))
        << plots->diagnosticNames().join(" ").toStdString();
    EXPECT_EQ(plots->diagnosticTitle(0), "alpha_mean");
    EXPECT_EQ(plots->diagnosticTitle(1), "match_quality_mean");
    EXPECT_FALSE(plots->diagnosticPoints(0).isEmpty());
    plots->diagnosticChoice(1)->setCurrentText("alpha_mean");  // the chooser redraws the plot
    EXPECT_EQ(plots->diagnosticTitle(1), "alpha_mean");
    EXPECT_EQ(plots->diagnosticPoints(1), plots->diagnosticPoints(0));
    auto* pending = window_->filterPanel()->findChild<QLabel*>("pendingLabel");
    ASSERT_NE(pending, nullptr);
    EXPECT_TRUE(pending->isHidden()) << "nothing changed since the log was opened";
    ASSERT_TRUE(window_->filterPanel()->selectFilter(QString::fromStdString(other)));
    EXPECT_FALSE(pending->isHidden()) << "another filter chosen but not applied";
    for (const auto& spec : window_->registry().filterParams(other))
        EXPECT_NE(window_->filterPanel()->form()->editor(QString::fromStdString(spec.name)),
                  nullptr)
            << spec.name;
    window_->restartSession();
    EXPECT_TRUE(pending->isHidden()) << "applied by the restart";
    ASSERT_TRUE(
        test::waitFor([&] { return window_->lastFrame() && window_->processedSteps() == 0; }));
    stepTo(6);
    EXPECT_EQ(window_->lastFrame()->snapshot->step, 6u);
    EXPECT_EQ(window_->filterPanel()->filterName().toStdString(), other);
    // basic reports nothing by name: the plots say so rather than staying empty.
    EXPECT_TRUE(plots->diagnosticNames().isEmpty());
    EXPECT_TRUE(plots->diagnosticTitle(0).contains("nothing reported by this filter"))
        << plots->diagnosticTitle(0).toStdString();
    test::screenshot(window_.get(), "main_window_" + QString::fromStdString(other));
}

TEST_F(MainWindowTest, Export) {
    open(test::dataset("aces.clf.gz"));
    stepTo(8);
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    const QString png = dir.filePath("map.png");
    ASSERT_TRUE(window_->exportMapPng(png));
    const QImage image(png);
    ASSERT_FALSE(image.isNull()) << "the PNG does not decode";
    const auto shown = window_->shownMap();
    ASSERT_TRUE(shown);
    const auto& grid = *shown;
    EXPECT_EQ(image.width(), static_cast<int>(grid.size_x));
    EXPECT_EQ(image.height(), static_cast<int>(grid.size_y));

    ASSERT_TRUE(window_->exportMapPgmYaml(dir.filePath("map.pgm")));
    EXPECT_FALSE(QImage(dir.filePath("map.pgm")).isNull());
    QFile yaml(dir.filePath("map.yaml"));
    ASSERT_TRUE(yaml.open(QIODevice::ReadOnly));
    EXPECT_TRUE(yaml.readAll().contains("image: map.pgm"));

    ASSERT_TRUE(window_->exportTrajectory(dir.filePath("trajectory.txt")));
    const auto poses = eval::readTrajectory(dir.filePath("trajectory.txt").toStdString());
    EXPECT_EQ(poses.size(), 8u);

    ASSERT_TRUE(window_->exportScreenshot(dir.filePath("shot.png")));
    EXPECT_FALSE(QImage(dir.filePath("shot.png")).isNull());

    // A folder that does not exist: a dialog, not a crash, and false.
    EXPECT_FALSE(window_->exportMapPng(dir.filePath("missing/sub/map.png")));
    ASSERT_TRUE(test::waitFor([&] { return visibleErrorBox(window_.get()) != nullptr; }, 5000));
    visibleErrorBox(window_.get())->close();
}

TEST_F(MainWindowTest, BadFileShowsDialog) {
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    const QString bad = dir.filePath("garbage.clf");
    {
        std::ofstream out(bad.toStdString());
        out << "FLASER this is not a number\nODOM x y z\n";
    }
    window_->openLog(bad);
    ASSERT_TRUE(test::waitFor([&] { return visibleErrorBox(window_.get()) != nullptr; }, 30000));
    QMessageBox* box = visibleErrorBox(window_.get());
    EXPECT_TRUE(box->text().contains("garbage.clf")) << box->text().toStdString();
    test::screenshot(window_.get(), "error_dialog_window");
    test::screenshot(box, "error_dialog");
    box->close();
    ASSERT_TRUE(test::waitFor([&] { return visibleErrorBox(window_.get()) == nullptr; }, 5000));

    window_->openLog(dir.filePath("does-not-exist.rawlog"));
    ASSERT_TRUE(test::waitFor([&] { return visibleErrorBox(window_.get()) != nullptr; }, 5000));
    EXPECT_TRUE(visibleErrorBox(window_.get())->text().contains("does-not-exist.rawlog"));
    visibleErrorBox(window_.get())->close();

    // Still alive: a good log opens and steps.
    open(test::dataset("aces.clf.gz"));
    stepTo(2);
    EXPECT_EQ(window_->processedSteps(), 2u);
}

TEST_F(MainWindowTest, FrameRateAtFullSpeed) {
    open(test::dataset("intel.clf.gz"));
    window_->setSpeed(0.0);
    // The GUI thread must stay responsive: a 20 ms timer keeps firing while the filter runs.
    int ticks = 0;
    QTimer probe;
    QObject::connect(&probe, &QTimer::timeout, [&] { ++ticks; });
    probe.start(20);
    window_->play();
    ASSERT_TRUE(test::waitFor([&] { return window_->isPlaying(); }, 5000));
    const std::uint64_t paints0 = window_->mapView()->paintCount();
    const quint64 frames0 = window_->framesShown();
    const std::size_t steps0 = window_->processedSteps();
    QElapsedTimer clock;
    clock.start();
    QTest::qWait(4000);
    const double s = static_cast<double>(clock.elapsed()) / 1000.0;
    const double fps = static_cast<double>(window_->mapView()->paintCount() - paints0) / s;
    const double frames_per_s = static_cast<double>(window_->framesShown() - frames0) / s;
    const double steps_per_s = static_cast<double>(window_->processedSteps() - steps0) / s;
    std::printf(
        "map view: %.1f repaints/s, %.1f frames/s received, %.1f steps/s, %d probe ticks in %.1f "
        "s\n",
        fps, frames_per_s, steps_per_s, ticks, s);
    test::screenshot(window_.get(), "main_window_intel_running");
    test::screenshot(window_->plotPanel(), "plots_intel");
    EXPECT_GT(window_->processedSteps(), steps0);
    EXPECT_LE(frames_per_s, 35.0);  // the worker throttles to ~30 frames per second
    EXPECT_GE(fps, 5.0 / kTimingSlack);
    // at least half of the 20 ms ticks
    EXPECT_GE(ticks, static_cast<int>(s * 50 * 0.5 / kTimingSlack));
    window_->pause();
    // The pause is complete when the final (unthrottled) frame of the run has arrived.
    ASSERT_TRUE(test::waitFor(
        [&] { return !window_->isPlaying() && !window_->lastFrame()->playing; }, 5000));
    const std::size_t paused_at = window_->processedSteps();
    QTest::qWait(300);
    EXPECT_EQ(window_->processedSteps(), paused_at);

    // A click on the best particle fills the inspector.
    const auto& snap = *window_->lastFrame()->snapshot;
    const auto& best = snap.particles[snap.best_index];
    const QPointF at = window_->mapView()->worldToScreen(best.pose.x, best.pose.y);
    QTest::mouseClick(window_->mapView(), Qt::LeftButton, Qt::NoModifier, at.toPoint());
    ASSERT_TRUE(window_->mapView()->selectedParticle().has_value());
    EXPECT_TRUE(window_->inspectorText().contains("weight"))
        << window_->inspectorText().toStdString();
    test::screenshot(window_.get(), "main_window_intel_inspector");
}

TEST_F(MainWindowTest, CompareInLockstep) {
    // The headline plugin against the basic filter when it is built, basic against itself if not.
    window_->filterPanel()->selectCompareFilter("annealed-ga");
    const std::string right = window_->filterPanel()->compareConfig().filter;
    open(test::dataset("aces.clf.gz"));
    window_->startCompare();  // at step 0, before any pose can be scored
    ASSERT_TRUE(
        test::waitFor([&] { return window_->compareView() && window_->lastCompareFrame(); }));
    auto* label = window_->findChild<QLabel*>("compareLabel");
    EXPECT_FALSE(label->text().contains("nan")) << label->text().toStdString();
    // Each pane says which filter it shows.
    EXPECT_EQ(window_->compareView()->caption().toStdString(), "right: " + right);
    EXPECT_TRUE(window_->mapView()->caption().startsWith("left: "))
        << window_->mapView()->caption().toStdString();
    stepTo(12);
    ASSERT_TRUE(test::waitFor([&] {
        return window_->lastCompareFrame() && window_->lastCompareFrame()->processed == 12;
    }));
    EXPECT_FALSE(window_->lastCompareFrame()->map_image.isNull());
    EXPECT_EQ(window_->lastCompareFrame()->snapshot->step, 12u);
    // Both runs score against aces.ref.txt at the same step, each pane with the reference drawn
    // in its own map frame.
    const QString summary = label->text();
    EXPECT_FALSE(window_->compareView()->reference().empty());
    EXPECT_FALSE(window_->mapView()->reference().empty());
    EXPECT_TRUE(summary.contains(QString::fromStdString(right))) << summary.toStdString();
    EXPECT_TRUE(summary.contains("ATE RMSE")) << summary.toStdString();
    // Seeking back moves both.
    window_->seekTo(6);
    ASSERT_TRUE(test::waitFor([&] { return window_->lastCompareFrame()->processed == 6; }));
    window_->runTo(60);
    ASSERT_TRUE(test::waitFor(
        [&] {
            return window_->processedSteps() == 60 && window_->lastCompareFrame()->processed == 60;
        },
        120000));
    // The plots carry the second filter too: its N_eff up to the step both are at.
    ASSERT_TRUE(test::waitFor([&] {
        const auto pts = window_->plotPanel()->compareNEffPoints();
        return !pts.isEmpty() && pts.back().x() == 60.0;
    })) << window_->plotPanel()->compareNEffPoints().size();
    test::screenshot(window_.get(), "compare_view");

    // Zoomed and panned together: the zoom button of one pane, a drag in the other.
    MapView* left = window_->mapView();
    MapView* other = window_->compareView();
    auto* zoom_in = left->findChild<QToolButton*>("zoomIn");
    ASSERT_NE(zoom_in, nullptr);
    const double before = left->scale();
    QTest::mouseClick(zoom_in, Qt::LeftButton);
    QTest::mouseClick(zoom_in, Qt::LeftButton);
    EXPECT_NEAR(other->scale(), left->scale(), 1e-9);
    EXPECT_NEAR(other->scale(), before * 1.25 * 1.25, 1e-6 * before);
    const QPoint from = other->rect().center();
    QTest::mousePress(other, Qt::LeftButton, {}, from);
    for (int i = 1; i <= 8; ++i) {
        QMouseEvent move(QEvent::MouseMove, from + QPoint(10 * i, 5 * i), Qt::NoButton,
                         Qt::LeftButton, Qt::NoModifier);
        QApplication::sendEvent(other, &move);
    }
    QTest::mouseRelease(other, Qt::LeftButton, {}, from + QPoint(80, 40));
    EXPECT_NEAR(left->centre().x(), other->centre().x(), 1e-9);
    EXPECT_NEAR(left->centre().y(), other->centre().y(), 1e-9);
    EXPECT_FALSE(left->autoFit());
    test::screenshot(window_.get(), "compare_view_zoomed_together");
}

TEST_F(MainWindowTest, ScanDrawnOnTheMapWalls) {
    open(test::dataset("aces.clf.gz"));
    window_->runTo(80);
    ASSERT_TRUE(test::waitFor(
        [&] { return window_->processedSteps() == 80 && !window_->lastFrame()->playing; }));
    const auto points = window_->mapView()->scanPoints();
    ASSERT_GT(points.size(), 50u);
    // The scan drawn at the best pose must land on the walls the filter mapped: most end
    // points lie on or next to an occupied cell (a wrong frame or angle puts them in space).
    const auto shown = window_->shownMap();
    ASSERT_TRUE(shown);
    const auto& grid = *shown;
    std::size_t on_wall = 0;
    for (const QPointF& p : points) {
        const int cx = grid.x2idx(p.x()), cy = grid.y2idx(p.y());
        bool hit = false;
        for (int dy = -1; dy <= 1 && !hit; ++dy)
            for (int dx = -1; dx <= 1 && !hit; ++dx) {
                const int x = cx + dx, y = cy + dy;
                if (x < 0 || y < 0 || x >= static_cast<int>(grid.size_x) ||
                    y >= static_cast<int>(grid.size_y))
                    continue;
                hit = map::cellFreeProbability(grid.at(static_cast<std::uint32_t>(x),
                                                       static_cast<std::uint32_t>(y))) <
                      0.35f;  // probability of free < 0.35: occupied
            }
        on_wall += hit;
    }
    const double fraction = static_cast<double>(on_wall) / static_cast<double>(points.size());
    std::printf("scan end points on mapped walls: %.2f of %zu\n", fraction, points.size());
    EXPECT_GT(fraction, 0.6);
    window_->mapView()->resize(900, 900);
    test::screenshot(window_->mapView(), "map_view_aces_step80");
}

TEST_F(MainWindowTest, IntelMidRunScoresAgainstGroundTruth) {
    window_->resize(1440, 900);
    open(test::dataset("intel.clf.gz"));
    ASSERT_TRUE(window_->scorePanel()->hasReference());
    window_->runTo(450);
    ASSERT_TRUE(test::waitFor(
        [&] { return window_->processedSteps() == 450 && !window_->lastFrame()->playing; },
        240000));
    const auto& ate = window_->scorePanel()->ate();
    ASSERT_TRUE(ate.has_value());
    EXPECT_EQ(ate->matched, 450u);  // intel.ref.txt has a pose at every scan time
    std::printf("intel, basic, 30 particles, step 450: ATE RMSE %.3f m\n", ate->rmse);
    EXPECT_LT(ate->rmse, 3.0);  // a sanity bound: a misaligned or mispaired score is far off
    ASSERT_TRUE(window_->scorePanel()->relative().has_value());
    EXPECT_GT(window_->scorePanel()->relative()->count, 0u);
    test::screenshot(window_.get(), "main_window_intel_step450");
    const auto& snap = *window_->lastFrame()->snapshot;
    const auto& best = snap.particles[snap.best_index].pose;
    window_->mapView()->centreOn(best.x, best.y, 60.0);
    QTest::qWait(50);
    test::screenshot(window_.get(), "main_window_intel_step450_zoom");
}

TEST_F(MainWindowTest, ErrorPlotFollowsTheReferenceAndAClickSeeksThere) {
    window_->resize(1440, 900);
    open(test::dataset("intel.clf.gz"));
    ASSERT_TRUE(window_->scorePanel()->hasReference());
    PlotPanel* plots = window_->plotPanel();
    EXPECT_TRUE(plots->positionErrorPoints().isEmpty());
    window_->runTo(200);
    ASSERT_TRUE(test::waitFor(
        [&] {
            return window_->processedSteps() == 200 && !window_->lastFrame()->playing &&
                   plots->positionErrorPoints().size() == 200;
        },
        240000));
    // One point per step (intel.ref.txt has a pose at every scan), the same errors the Scores
    // panel summarises, and the heading error beside it.
    const QVector<QPointF> pos = plots->positionErrorPoints();
    const QVector<QPointF> head = plots->headingErrorPoints();
    ASSERT_EQ(head.size(), pos.size());
    EXPECT_DOUBLE_EQ(pos.front().x(), 1.0);
    EXPECT_DOUBLE_EQ(pos.back().x(), 200.0);
    double worst = 0.0;
    for (const QPointF& p : pos) worst = std::max(worst, p.y());
    ASSERT_TRUE(window_->scorePanel()->ate().has_value());
    EXPECT_DOUBLE_EQ(worst, window_->scorePanel()->ate()->max);
    for (const QPointF& p : head) EXPECT_LE(std::fabs(p.y()), 180.0);
    test::screenshot(plots, "plots_error_against_reference_intel_step200");
    // A click at step 120 of the error plot seeks there.
    auto* view = plots->errorView();
    auto* chart = view->chart();
    const QPointF at = chart->mapToPosition(QPointF(120.0, worst / 2.0), chart->series().first());
    QTest::mouseClick(view->viewport(), Qt::LeftButton, {},
                      view->mapFromScene(chart->mapToScene(at)));
    ASSERT_TRUE(test::waitFor(
        [&] { return window_->processedSteps() == 120 && !window_->lastFrame()->playing; }));
    // And the diversity plot too.
    auto* div = plots->diversityView();
    const QPointF at2 =
        div->chart()->mapToPosition(QPointF(60.0, 10.0), div->chart()->series().first());
    QTest::mouseClick(div->viewport(), Qt::LeftButton, {},
                      div->mapFromScene(div->chart()->mapToScene(at2)));
    ASSERT_TRUE(test::waitFor([&] { return window_->processedSteps() == 60; }));
}

TEST_F(MainWindowTest, MapHasAScaleBarALegendAGridAndZoomButtons) {
    window_->resize(1440, 900);
    open(test::dataset("aces.clf.gz"));
    stepTo(60);
    MapView* view = window_->mapView();
    // The scale bar is 1, 2 or 5 times a power of ten, drawn 60-150 px long.
    const auto checkBar = [&] {
        const double m = view->scaleBarMetres();
        const double mantissa = m / std::pow(10.0, std::floor(std::log10(m) + 1e-9));
        EXPECT_TRUE(std::fabs(mantissa - 1.0) < 1e-9 || std::fabs(mantissa - 2.0) < 1e-9 ||
                    std::fabs(mantissa - 5.0) < 1e-9)
            << m;
        EXPECT_GE(m * view->scale(), 60.0) << m;
        EXPECT_LE(m * view->scale(), 150.0) << m;
    };
    checkBar();
    // The buttons zoom by the same steps as the View menu, and Fit fits again.
    const double fitted = view->scale();
    QTest::mouseClick(view->findChild<QToolButton*>("zoomIn"), Qt::LeftButton);
    EXPECT_NEAR(view->scale(), fitted * 1.25, 1e-9);
    checkBar();
    QTest::mouseClick(view->findChild<QToolButton*>("zoomIn"), Qt::LeftButton);
    QTest::mouseClick(view->findChild<QToolButton*>("zoomOut"), Qt::LeftButton);
    EXPECT_NEAR(view->scale(), fitted * 1.25, 1e-9);
    QTest::mouseClick(view->findChild<QToolButton*>("zoomFit"), Qt::LeftButton);
    EXPECT_NEAR(view->scale(), fitted, 1e-9);
    // The grid is off until View > Metric grid.
    EXPECT_FALSE(view->grid());
    auto* grid = window_->findChild<QAction*>("metricGrid");
    ASSERT_NE(grid, nullptr);
    grid->trigger();
    EXPECT_TRUE(view->grid());
    view->resize(900, 700);
    QTest::qWait(50);
    test::screenshot(view, "map_view_aces_scale_bar_legend_grid");
    grid->trigger();
    EXPECT_FALSE(view->grid());
}

TEST_F(MainWindowTest, InputWarningsAreShownInTheWindow) {
    // An odometry jump the reader drops and names.
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    const QString log = dir.filePath("aces-jump.clf");
    ASSERT_GT(test::writeAcesWithOdometryJump(log), 0);
    open(log);
    window_->runTo(60);
    ASSERT_TRUE(test::waitFor([&] { return window_->summaryText().contains("Input warnings"); }))
        << window_->summaryText().toStdString();
    EXPECT_TRUE(window_->summaryText().contains(log + ":")) << window_->summaryText().toStdString();
    EXPECT_TRUE(window_->statusBar()->currentMessage().contains("input warning"))
        << window_->statusBar()->currentMessage().toStdString();
    // Another log starts without them.
    window_->openLog(test::dataset("aces.clf.gz"));
    ASSERT_TRUE(test::waitFor([&] {
        return window_->currentLog().endsWith("radish/aces.clf.gz") &&
               window_->processedSteps() == 0;
    }));
    EXPECT_FALSE(window_->summaryText().contains("Input warnings"))
        << window_->summaryText().toStdString();
}

LARGE_LOG_TEST_F(MainWindowTest, LargestLogKeepsTheWindowResponsive) {
    // freiburg-079 is the largest bundled log: summarising, reading and running it happen on
    // the worker thread while a 20 ms timer on the GUI thread must keep firing.
    int ticks = 0;
    QTimer probe;
    QObject::connect(&probe, &QTimer::timeout, [&] { ++ticks; });
    probe.start(20);
    QElapsedTimer clock;
    clock.start();
    open(test::dataset("freiburg-079.clf.gz"));
    std::printf("freiburg-079: %s\n",
                window_->summaryText().section('\n', 0, 3).toStdString().c_str());
    window_->setSpeed(0.0);
    playFor(3000);
    const double s = static_cast<double>(clock.elapsed()) / 1000.0;
    std::printf("%d probe ticks in %.1f s (%.0f%% of 50/s), %zu steps\n", ticks, s, ticks / s * 2.0,
                window_->processedSteps());
    EXPECT_GT(window_->processedSteps(), 0u);
    EXPECT_GE(ticks, static_cast<int>(s * 50 * 0.5));
}

TEST_F(MainWindowTest, RealTimePacingFollowsTheSpeed) {
    open(test::dataset("aces.clf.gz"));
    stepTo(1);
    const double t0 = window_->lastFrame()->step->timestamp;
    window_->setSpeed(5.0);
    QElapsedTimer clock;
    clock.start();
    playFor(3000);
    const double wall = static_cast<double>(clock.elapsed()) / 1000.0;
    const double logged = window_->lastFrame()->step->timestamp - t0;
    std::printf("x5: %.1f s of log in %.1f s wall (%zu steps)\n", logged, wall,
                window_->processedSteps());
    // Paced to 5x the log's clock: never ahead of it by more than a scan, not far behind.
    EXPECT_LE(logged, 5.0 * wall + 5.0);
    EXPECT_GE(logged, 0.5 * 5.0 * 3.0);
}

LARGE_LOG_TEST_F(MainWindowTest, RealTimePacingPlaysOnWhereTheLogsClockJumps) {
    // infinite-corridor's clock steps back at scan 1, then jumps from -0.913 to 4294970000 s
    // (and stays there): paced by the raw times, scan 2 would wait the 10 s cap, and every scan
    // after it as well.
    open(test::dataset("infinite-corridor.clf.gz"));
    stepTo(1);
    window_->setSpeed(1.0);
    playFor(3000);
    std::printf("x1 on infinite-corridor: %zu steps in 3 s\n", window_->processedSteps());
    EXPECT_GE(static_cast<double>(window_->processedSteps()), 20.0 / kTimingSlack);
}

// Counts the pixels of `image` within 40 (sum of channel differences) of `colour`.
static int pixelsNear(const QImage& image, const QColor& colour) {
    int n = 0;
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x) {
            const QColor c = image.pixelColor(x, y);
            if (std::abs(c.red() - colour.red()) + std::abs(c.green() - colour.green()) +
                    std::abs(c.blue() - colour.blue()) <
                40)
                ++n;
        }
    return n;
}

TEST_F(MainWindowTest, SelectedParticleShowsItsMatchRegionAndGaussian) {
    ASSERT_TRUE(window_->registry().contains("annealed-ga")) << "the plugin is not built";
    open(test::dataset("aces.clf.gz"));
    ASSERT_TRUE(window_->filterPanel()->selectFilter("annealed-ga"));
    window_->filterPanel()->setParticles(8);
    window_->restartSession();
    ASSERT_TRUE(
        test::waitFor([&] { return window_->lastFrame() && window_->processedSteps() == 0; }));
    // Step until the proposal has built its Gaussian (E7) for the best particle.
    const auto bestProposal = [&]() -> const filter::ProposalView* {
        const auto& snap = window_->lastFrame()->snapshot;
        if (!snap || snap->best_index >= snap->particles.size()) return nullptr;
        return &snap->particles[snap->best_index].proposal;
    };
    for (std::size_t n = 1; n <= 60; ++n) {
        stepTo(n);
        const auto* q = bestProposal();
        if (q && q->has_gaussian && q->has_match) break;
    }
    const auto* q = bestProposal();
    ASSERT_TRUE(q && q->has_gaussian && q->has_match) << "no match in 60 steps";
    EXPECT_GT(q->cov[0], 0.0);
    EXPECT_GT(q->cov[8], 0.0);
    EXPECT_NEAR(q->region_linear, 0.05, 1e-12);  // ALGORITHM.md section 12's R_l

    // Zoomed in on the match: nothing cyan or orange until the particle is selected.
    MapView* view = window_->mapView();
    view->centreOn(q->mean.x, q->mean.y, 3000.0);  // 3 px per mm
    QTest::qWait(100);
    const QImage before = view->grab().toImage();
    const int cyan0 = pixelsNear(before, MapView::kMatchRegionColour);
    const int orange0 = pixelsNear(before, MapView::kGaussianColour);
    view->selectParticle(window_->lastFrame()->snapshot->best_index);
    QTest::qWait(100);
    const QImage after = view->grab().toImage();
    EXPECT_GT(pixelsNear(after, MapView::kMatchRegionColour), cyan0 + 100);
    EXPECT_GT(pixelsNear(after, MapView::kGaussianColour), orange0 + 100);
    const QString text = window_->inspectorText();
    EXPECT_TRUE(text.contains("match quality")) << text.toStdString();
    EXPECT_TRUE(text.contains("K grid")) << text.toStdString();
    EXPECT_TRUE(text.contains("Gaussian mu")) << text.toStdString();
    after.save(QString(RBPF_GUI_SCREENSHOT_DIR) + "/selected_particle_proposal.png");
    test::screenshot(window_.get(), "main_window_selected_particle");
}

// A click within a few screen pixels of a particle selects it at any zoom: fitted to the map
// (the particles a pixel or two apart), zoomed out four times, and zoomed in to 2 px per mm; a
// click far from every particle selects none.
TEST_F(MainWindowTest, ParticlesAreClickableAtEveryZoom) {
    open(test::dataset("aces.clf.gz"));
    window_->filterPanel()->setParticles(8);
    window_->restartSession();
    ASSERT_TRUE(
        test::waitFor([&] { return window_->lastFrame() && window_->processedSteps() == 0; }));
    stepTo(20);
    MapView* view = window_->mapView();
    const auto particles = [&] { return window_->lastFrame()->snapshot->particles; };
    const auto clickNear = [&](std::size_t k) {
        const auto ps = particles();
        const QPointF at = view->worldToScreen(ps[k].pose.x, ps[k].pose.y) + QPointF(3.0, -2.0);
        QTest::mouseClick(view, Qt::LeftButton, {}, at.toPoint());
        QTest::qWait(50);
        return at;
    };
    const auto selectedWithin = [&](const QPointF& click, double px) {
        const QString text = window_->inspectorText();
        const auto ps = particles();
        for (std::size_t i = 0; i < ps.size(); ++i) {
            if (!text.startsWith(QString("particle %1").arg(i))) continue;
            const QPointF d = view->worldToScreen(ps[i].pose.x, ps[i].pose.y) - click;
            return std::hypot(d.x(), d.y()) <= px;
        }
        return false;
    };
    view->fit();
    QTest::qWait(50);
    QPointF click = clickNear(5);
    EXPECT_TRUE(selectedWithin(click, 8.0)) << window_->inspectorText().toStdString();
    view->zoomBy(0.25);
    QTest::qWait(50);
    click = clickNear(2);
    EXPECT_TRUE(selectedWithin(click, 8.0)) << window_->inspectorText().toStdString();
    const auto p7 = particles()[7].pose;
    view->centreOn(p7.x, p7.y, 2000.0);
    QTest::qWait(50);
    click = clickNear(7);
    EXPECT_TRUE(selectedWithin(click, 8.0)) << window_->inspectorText().toStdString();
    EXPECT_TRUE(window_->inspectorText().startsWith("particle 7"))
        << "zoomed in, the particle clicked is the one selected";
    test::screenshot(window_.get(), "main_window_particle_clicked_zoomed_in");
    // Far from every particle: the selection is cleared.
    view->fit();
    QTest::qWait(50);
    const QPointF corner(5.0, 5.0);
    QTest::mouseClick(view, Qt::LeftButton, {}, corner.toPoint());
    QTest::qWait(50);
    EXPECT_FALSE(window_->inspectorText().startsWith("particle"))
        << window_->inspectorText().toStdString();
}

// The scan inspector plots the current scan's ranges by beam angle and tells the beams that
// returned from those without a return (at the sensor's range) and the invalid ones (NaN,
// negative): a 4-beam CARMEN log with one of each, then aces.
TEST_F(MainWindowTest, ScanInspectorMarksNoReturnAndInvalidBeams) {
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    const QString tiny = dir.filePath("tiny.log");
    {
        QFile f(tiny);
        ASSERT_TRUE(f.open(QIODevice::WriteOnly));
        f.write(
            "PARAM robot_front_laser_max 10.0 nohost 0\n"
            "ODOM 0 0 0 0 0 0 1.0 nohost 1.0\n"
            "FLASER 4 1.5 nan 10.0 -1 9 9 9 7 7 7 1.5 nohost 1.5\n"
            "ODOM 2 4 1.0 0 0 0 2.0 nohost 2.0\n"
            "FLASER 4 0.005 2 3 4 9 9 9 7 7 7 3.0 nohost 3.0\n");
    }
    open(tiny);
    stepTo(1);
    PlotPanel* plots = window_->plotPanel();
    ASSERT_TRUE(test::waitFor([&] { return plots->scanCounts().returns > 0; }));
    EXPECT_EQ(plots->scanCounts().returns, 1);
    EXPECT_EQ(plots->scanCounts().no_return, 1);  // 10.0: the sensor's maximum
    EXPECT_EQ(plots->scanCounts().invalid, 2);    // nan, -1
    EXPECT_TRUE(plots->scanTitle().contains("scan 1: 1 returns, 1 no return"))
        << plots->scanTitle().toStdString();

    window_->openLog(test::dataset("aces.clf.gz"));
    ASSERT_TRUE(test::waitFor([&] {
        return window_->currentLog().endsWith("radish/aces.clf.gz") && window_->lastFrame() &&
               window_->processedSteps() == 0;
    }));
    stepTo(5);
    const auto& scan = window_->lastFrame()->step->scan;
    int valid = 0;
    for (unsigned char v : scan.valid) valid += v ? 1 : 0;
    EXPECT_EQ(plots->scanCounts().returns, valid);
    EXPECT_EQ(
        plots->scanCounts().returns + plots->scanCounts().no_return + plots->scanCounts().invalid,
        static_cast<int>(scan.size()));
    EXPECT_TRUE(plots->scanTitle().startsWith("scan 5:")) << plots->scanTitle().toStdString();
    test::screenshot(window_.get(), "main_window_scan_inspector");
    test::screenshot(plots, "plot_panel_scan_inspector");
}

// A log cut short (a gzip copy that did not finish) opens with the scans before the cut, and the
// Log summary says where it ends.
TEST_F(MainWindowTest, ALogCutShortOpensWithWhatWasReadable) {
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    const QString cut = dir.filePath("intel-cut.clf.gz");
    {
        QFile in(test::dataset("intel.clf.gz"));
        ASSERT_TRUE(in.open(QIODevice::ReadOnly));
        QFile out(cut);
        ASSERT_TRUE(out.open(QIODevice::WriteOnly));
        out.write(in.read(120000));
    }
    open(cut);
    ASSERT_TRUE(test::waitFor([&] {
        return window_->summaryText().contains("truncated gzip data");
    })) << window_->summaryText().toStdString();
    EXPECT_TRUE(window_->summaryText().contains("scans before it are shown"));
    stepTo(3);
    EXPECT_EQ(window_->processedSteps(), 3u);
}

// File > Save session, then File > Open session after another log and another filter were
// chosen: the saved log comes back at the saved step with its filter settings in the panel, and
// goes on exactly as the run it was saved from. A filter that cannot save and a file that is no
// session give dialogs, and leave the log shown as it was.
TEST_F(MainWindowTest, ASavedSessionOpensAgainAndGoesOnAsTheRunItWasSavedFrom) {
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    const QString file = dir.filePath("aces.rbpf-session");
    open(test::dataset("aces.clf.gz"));
    ASSERT_TRUE(window_->filterPanel()->selectFilter("basic"));
    window_->filterPanel()->setParticles(10);
    window_->filterPanel()->setSeed(5);
    window_->restartSession();
    ASSERT_TRUE(
        test::waitFor([&] { return window_->lastFrame() && window_->processedSteps() == 0; }));
    stepTo(60);
    QSignalSpy saved(window_.get(), &MainWindow::sessionSaved);
    window_->saveSession(file);
    ASSERT_TRUE(test::waitFor([&] { return saved.count() == 1; })) << "no sessionSaved";
    EXPECT_EQ(saved.front().at(1).toULongLong(), 60u);
    stepTo(100);
    const auto expected = window_->lastFrame()->snapshot->best_path;

    // Another log, another filter, then the session.
    window_->openLog(test::dataset("intel.clf.gz"));
    ASSERT_TRUE(test::waitFor(
        [&] {
            return window_->currentLog().endsWith("intel.clf.gz") && window_->lastFrame() &&
                   window_->processedSteps() == 0;
        },
        60000));
    ASSERT_TRUE(window_->filterPanel()->selectFilter("annealed-ga"));
    window_->filterPanel()->setParticles(3);
    window_->openSession(file);
    ASSERT_TRUE(test::waitFor(
        [&] {
            return window_->currentLog().endsWith("aces.clf.gz") && window_->processedSteps() == 60;
        },
        60000))
        << "the session did not open at step 60";
    EXPECT_FALSE(visibleErrorBox(window_.get()));
    const auto panel = window_->filterPanel()->config();
    EXPECT_EQ(panel.filter, "basic");
    EXPECT_EQ(panel.particles, 10u);
    EXPECT_EQ(panel.seed, 5u);
    EXPECT_FALSE(window_->filterPanel()->pending());
    test::screenshot(window_.get(), "main_window_session_opened_at_60");
    stepTo(100);
    const auto resumed = window_->lastFrame()->snapshot->best_path;
    ASSERT_EQ(resumed.size(), expected.size());
    for (std::size_t i = 0; i < resumed.size(); ++i) {
        ASSERT_EQ(resumed[i].pose.x, expected[i].pose.x) << "pose " << i;
        ASSERT_EQ(resumed[i].pose.y, expected[i].pose.y) << "pose " << i;
        ASSERT_EQ(resumed[i].pose.theta, expected[i].pose.theta) << "pose " << i;
    }
    // Back before the saved step and forward again: the same run.
    window_->seekTo(30);
    ASSERT_TRUE(test::waitFor([&] { return window_->processedSteps() == 30; }));
    stepTo(100);
    EXPECT_EQ(window_->lastFrame()->snapshot->best_path.back().pose.x, expected.back().pose.x);

    // A file that is no session: a dialog naming it; the log stays.
    const QString bogus = dir.filePath("notes.rbpf-session");
    {
        QFile f(bogus);
        ASSERT_TRUE(f.open(QIODevice::WriteOnly));
        f.write("not a session\n");
    }
    window_->openSession(bogus);
    ASSERT_TRUE(test::waitFor([&] { return visibleErrorBox(window_.get()) != nullptr; }));
    EXPECT_TRUE(visibleErrorBox(window_.get())->text().contains(bogus + ": not an rbpf session"))
        << visibleErrorBox(window_.get())->text().toStdString();
    visibleErrorBox(window_.get())->close();
    EXPECT_TRUE(window_->currentLog().endsWith("aces.clf.gz"));
    EXPECT_EQ(window_->processedSteps(), 100u);

    // mrpt-rbpf keeps its state in MRPT's own objects: it says so, and writes nothing.
    ASSERT_TRUE(window_->filterPanel()->selectFilter("mrpt-rbpf"));
    window_->filterPanel()->setParticles(2);
    window_->restartSession();
    ASSERT_TRUE(
        test::waitFor([&] { return window_->lastFrame() && window_->processedSteps() == 0; }));
    stepTo(2);
    const QString none = dir.filePath("mrpt.rbpf-session");
    window_->saveSession(none);
    ASSERT_TRUE(test::waitFor([&] { return visibleErrorBox(window_.get()) != nullptr; }));
    EXPECT_TRUE(visibleErrorBox(window_.get())->text().contains("cannot save its state"))
        << visibleErrorBox(window_.get())->text().toStdString();
    EXPECT_FALSE(QFileInfo::exists(none));
    test::screenshot(window_.get(), "main_window_session_cannot_save");
}
