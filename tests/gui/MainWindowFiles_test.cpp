// The main window's file handling, driven through Qt itself: drag and drop of real logs, the
// Open and export dialogs (found while modal, typed into, accepted), settings kept between two
// windows, and the recent files menu.
#include "FilterPanel.h"
#include "FrameRenderer.h"
#include "GuiTestSupport.h"
#include "MainWindow.h"
#include "MapView.h"
#include "ScopedSettings.h"
#include "WindowDriver.h"

#include <rbpf/eval/TrajectoryIO.h>
#include <rbpf/export/MapImage.h>

#include <rbpf/map/GridCells.h>

#include <QAction>
#include <QComboBox>
#include <QCoreApplication>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QElapsedTimer>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QImage>
#include <QLineEdit>
#include <QMenu>
#include <QMessageBox>
#include <QMimeData>
#include <QRegularExpression>
#include <QSettings>
#include <QTemporaryDir>
#include <QTimer>
#include <QUrl>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>

using namespace rbpf;
using namespace rbpf::gui;

namespace {

const QString kRawlog =
    "/usr/share/mrpt/datasets/2006-01ENE-21-SENA_Telecom Faculty_one_loop_only.rawlog";

MainWindowOptions options(bool use_settings) {
    MainWindowOptions o;
    o.plugin_paths = {RBPF_PLUGIN_DIR};
    o.use_settings = use_settings;
    return o;
}

std::unique_ptr<MainWindow> showWindow(bool use_settings) {
    test::app();
    auto w = std::make_unique<MainWindow>(options(use_settings));
    w->show();
    EXPECT_TRUE(QTest::qWaitForWindowExposed(w.get()));
    return w;
}

QAction* action(QWidget* w, const QString& text) {
    for (QAction* a : w->findChildren<QAction*>())
        if (a->text() == text) return a;
    return nullptr;
}

/// What the dialog looked like when the scripted user met it.
struct DialogSeen {
    bool found = false;
    QString title;
    QString directory;
    QFileDialog::AcceptMode mode = QFileDialog::AcceptOpen;
    QString prefilled;  ///< the file name box as the dialog opened
};

/// Arms a timer that waits for a modal QFileDialog, enters `path` in its file name box and
/// presses Return (an empty `path`: presses Escape). Call right before triggering the action
/// that opens the dialog; the dialog's own event loop runs the timer. The path is pasted, as
/// a user may: typed key by key, the dialog's directory completion rewrites it mid-way. When
/// no file dialog shows up within 5 s, whatever modal widget there is gets closed (so the test
/// fails instead of hanging) and `found` stays false.
std::shared_ptr<DialogSeen> answerFileDialog(const QString& path) {
    auto seen = std::make_shared<DialogSeen>();
    auto* timer = new QTimer(&test::app());
    timer->setInterval(20);
    auto attempts = std::make_shared<int>(0);
    QObject::connect(timer, &QTimer::timeout, [timer, seen, path, attempts] {
        auto* dialog = qobject_cast<QFileDialog*>(QApplication::activeModalWidget());
        if (!dialog || !dialog->isVisible()) {
            if (++*attempts < 250) return;
            timer->stop();
            timer->deleteLater();
            if (QWidget* other = QApplication::activeModalWidget()) other->close();
            return;
        }
        timer->stop();
        timer->deleteLater();
        seen->found = true;
        seen->title = dialog->windowTitle();
        seen->directory = dialog->directory().absolutePath();
        seen->mode = dialog->acceptMode();
        auto* edit = dialog->findChild<QLineEdit*>("fileNameEdit");
        if (edit) seen->prefilled = edit->text();
        if (path.isEmpty() || !edit) {
            QTest::keyClick(dialog, Qt::Key_Escape);
            return;
        }
        edit->setFocus();
        edit->clear();
        edit->insert(path);
        QTest::keyClick(edit, Qt::Key_Return);
    });
    timer->start();
    return seen;
}

using test::openAndWait;
using test::stepTo;
using test::visibleErrorBox;

/// Sends a drag-enter with `mime` to the window; true when the window accepted it.
bool dragEnterAccepted(MainWindow& w, QMimeData& mime) {
    QDragEnterEvent enter(QPoint(200, 200), Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(&w, &enter);
    return enter.isAccepted();
}

/// Drags `file` onto the map view and drops it, as a file manager would.
void dropFile(MainWindow& w, const QString& file) {
    QMimeData mime;
    mime.setUrls({QUrl::fromLocalFile(file)});
    ASSERT_TRUE(dragEnterAccepted(w, mime)) << file.toStdString();
    QDropEvent drop(QPointF(200, 200), Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(&w, &drop);
    EXPECT_TRUE(drop.isAccepted());
}

void writeText(const QString& path, const char* text) {
    std::ofstream out(path.toStdString());
    out << text;
}

/// The first number after `key:` in a YAML text (and, for a list, the second one too).
std::vector<double> yamlNumbers(const QString& yaml, const QString& key) {
    const QRegularExpression re("^" + key + R"(:\s*\[?\s*([-+0-9.eE]+)(?:\s*,\s*([-+0-9.eE]+))?)",
                                QRegularExpression::MultilineOption);
    const auto m = re.match(yaml);
    std::vector<double> out;
    if (!m.hasMatch()) return out;
    for (int i = 1; i <= 2; ++i)
        if (!m.captured(i).isEmpty()) out.push_back(m.captured(i).toDouble());
    return out;
}

}  // namespace

TEST(MainWindowFilesTest, DragEnterAcceptsOnlyLocalFiles) {
    auto w = showWindow(false);
    QMimeData local;
    local.setUrls({QUrl::fromLocalFile(test::dataset("aces.clf.gz"))});
    EXPECT_TRUE(dragEnterAccepted(*w, local));
    QMimeData spaces;  // the MRPT sample's path has spaces
    spaces.setUrls({QUrl::fromLocalFile(kRawlog)});
    EXPECT_TRUE(dragEnterAccepted(*w, spaces));
    QMimeData remote;
    remote.setUrls({QUrl("https://example.org/aces.clf.gz")});
    EXPECT_FALSE(dragEnterAccepted(*w, remote));
    QMimeData text;
    text.setText(test::dataset("aces.clf.gz"));
    EXPECT_FALSE(dragEnterAccepted(*w, text));
    QMimeData folder;
    folder.setUrls({QUrl::fromLocalFile(QString(RBPF_DATASETS_DIR) + "/radish")});
    EXPECT_FALSE(dragEnterAccepted(*w, folder));
    QMimeData mixed;  // a remote URL first, then a local file: the local file is taken
    mixed.setUrls({QUrl("https://example.org/x.rawlog"), QUrl::fromLocalFile(kRawlog)});
    EXPECT_TRUE(dragEnterAccepted(*w, mixed));
    // Nothing was opened by merely dragging over the window.
    QTest::qWait(100);
    EXPECT_TRUE(w->currentLog().isEmpty());
}

TEST(MainWindowFilesTest, DropOpensLogs) {
    auto w = showWindow(false);
    w->resize(1400, 900);
    dropFile(*w, kRawlog);
    ASSERT_TRUE(test::waitFor([&] { return w->lastFrame() && w->currentLog() == kRawlog; }, 60000));
    EXPECT_TRUE(w->summaryText().contains("scans")) << w->summaryText().toStdString();
    EXPECT_TRUE(w->windowTitle().contains("one_loop_only.rawlog"))
        << w->windowTitle().toStdString();
    EXPECT_EQ(w->recentFiles().value(0), kRawlog);
    stepTo(*w, 20);
    ASSERT_TRUE(w->lastFrame()->snapshot);
    EXPECT_EQ(w->lastFrame()->snapshot->step, 20u);
    EXPECT_FALSE(w->mapView()->frame()->map_image.isNull());
    test::screenshot(w.get(), "drop_rawlog_step20");

    // A second drop replaces the log.
    dropFile(*w, test::dataset("aces.clf.gz"));
    ASSERT_TRUE(test::waitFor(
        [&] {
            return w->currentLog().endsWith("radish/aces.clf.gz") && w->lastFrame() &&
                   w->processedSteps() == 0;
        },
        60000));
    stepTo(*w, 5);
    EXPECT_EQ(w->recentFiles().size(), 2);
    EXPECT_TRUE(w->recentFiles().value(0).endsWith("aces.clf.gz"));
    EXPECT_EQ(w->recentFiles().value(1), kRawlog);
}

TEST(MainWindowFilesTest, DropOfNonLogShowsDialog) {
    auto w = showWindow(false);
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    const QString notes = dir.filePath("notes.txt");
    writeText(notes, "shopping list: milk, eggs\n");
    dropFile(*w, notes);
    ASSERT_TRUE(test::waitFor([&] { return visibleErrorBox(w.get()) != nullptr; }, 30000));
    QMessageBox* box = visibleErrorBox(w.get());
    EXPECT_TRUE(box->text().contains("notes.txt")) << box->text().toStdString();
    EXPECT_TRUE(w->currentLog().isEmpty());
    EXPECT_TRUE(w->recentFiles().isEmpty());  // a file that did not open is not "recent"
    test::screenshot(w.get(), "drop_non_log_dialog");
    box->close();

    // Still working: a good log dropped next opens and runs.
    dropFile(*w, test::dataset("aces.clf.gz"));
    ASSERT_TRUE(test::waitFor([&] { return w->lastFrame() != nullptr; }, 60000));
    stepTo(*w, 3);
    EXPECT_EQ(w->processedSteps(), 3u);
}

TEST(MainWindowFilesTest, OpenDialogOpensTheTypedPath) {
    auto w = showWindow(false);
    QAction* open = action(w.get(), "&Open log...");
    ASSERT_NE(open, nullptr);
    auto seen = answerFileDialog(test::dataset("aces.clf.gz"));
    open->trigger();  // returns once the scripted user has accepted the dialog
    ASSERT_TRUE(seen->found) << "File > Open did not show a Qt file dialog";
    EXPECT_EQ(seen->title, "Open log");
    EXPECT_EQ(seen->mode, QFileDialog::AcceptOpen);
    ASSERT_TRUE(test::waitFor([&] { return w->lastFrame() != nullptr; }, 60000));
    EXPECT_TRUE(w->currentLog().endsWith("radish/aces.clf.gz")) << w->currentLog().toStdString();
    EXPECT_TRUE(w->scorePanel() != nullptr);
    stepTo(*w, 2);

    // Cancelling opens nothing and changes nothing.
    auto cancelled = answerFileDialog(QString());
    open->trigger();
    ASSERT_TRUE(cancelled->found);
    QTest::qWait(200);
    EXPECT_TRUE(w->currentLog().endsWith("radish/aces.clf.gz"));
    EXPECT_EQ(w->processedSteps(), 2u);
    EXPECT_EQ(visibleErrorBox(w.get()), nullptr);
}

TEST(MainWindowFilesTest, ExportDialogsWriteDecodableFiles) {
    auto w = showWindow(false);
    w->resize(1400, 900);
    openAndWait(*w, test::dataset("aces.clf.gz"));
    stepTo(*w, 8);
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    const auto shown = w->shownMap();
    ASSERT_TRUE(shown);
    const auto& grid = *shown;

    const auto exportVia = [&](const QString& text, const QString& typed) {
        QAction* a = action(w.get(), text);
        EXPECT_NE(a, nullptr) << text.toStdString();
        if (!a) return false;
        auto seen = answerFileDialog(typed);
        a->trigger();
        EXPECT_EQ(seen->mode, QFileDialog::AcceptSave) << text.toStdString();
        return seen->found;
    };

    // Each dialog opens on a default name, in a folder that can be written (the log's is not).
    const auto prefilledBy = [&](const QString& text) {
        auto seen = answerFileDialog(QString());  // looks, then cancels
        action(w.get(), text)->trigger();
        EXPECT_TRUE(seen->found) << text.toStdString();
        EXPECT_TRUE(QFileInfo(seen->directory).isWritable()) << seen->directory.toStdString();
        return seen->prefilled;
    };
    EXPECT_EQ(prefilledBy("Export map PNG..."), "aces-step-8-map.png");
    EXPECT_EQ(prefilledBy("Export map PGM + YAML..."), "aces-step-8-map.pgm");
    EXPECT_EQ(prefilledBy("Export trajectory..."), "aces-step-8-trajectory.txt");
    EXPECT_EQ(prefilledBy("Export screenshot..."), "aces-step-8-screenshot.png");

    // Typed without a suffix: the filter's suffix is added.
    ASSERT_TRUE(exportVia("Export map PNG...", dir.filePath("map")));
    const QImage png(dir.filePath("map.png"));
    ASSERT_FALSE(png.isNull()) << "map.png missing or not a PNG";
    EXPECT_EQ(png.width(), static_cast<int>(grid.size_x));
    EXPECT_EQ(png.height(), static_cast<int>(grid.size_y));

    ASSERT_TRUE(exportVia("Export map PGM + YAML...", dir.filePath("grid.pgm")));
    const QImage pgm(dir.filePath("grid.pgm"));
    ASSERT_FALSE(pgm.isNull()) << "grid.pgm missing or not a PGM";
    EXPECT_EQ(pgm.size(), png.size());
    QFile yaml_file(dir.filePath("grid.yaml"));
    ASSERT_TRUE(yaml_file.open(QIODevice::ReadOnly)) << "grid.yaml missing";
    const QString yaml = QString::fromUtf8(yaml_file.readAll());
    EXPECT_TRUE(
        yaml.contains(QRegularExpression("^image: grid.pgm$", QRegularExpression::MultilineOption)))
        << yaml.toStdString();
    const auto resolution = yamlNumbers(yaml, "resolution");
    ASSERT_EQ(resolution.size(), 1u) << yaml.toStdString();
    EXPECT_NEAR(resolution[0], grid.resolution, 1e-6);
    const auto origin = yamlNumbers(yaml, "origin");
    ASSERT_EQ(origin.size(), 2u) << yaml.toStdString();
    EXPECT_NEAR(origin[0], grid.x_min, 1e-5);
    EXPECT_NEAR(origin[1], grid.y_min, 1e-5);
    // The origin is the lower-left corner: a pixel of the image maps back onto the same cell.
    const int px = pgm.width() / 2, py = pgm.height() / 3;
    const double x = origin[0] + (px + 0.5) * resolution[0];
    const double y = origin[1] + (pgm.height() - py - 0.5) * resolution[0];
    EXPECT_EQ(grid.x2idx(x), px);
    EXPECT_EQ(grid.y2idx(y), pgm.height() - 1 - py);

    ASSERT_TRUE(exportVia("Export trajectory...", dir.filePath("path.txt")));
    const auto poses = eval::readTrajectory(dir.filePath("path.txt").toStdString());
    ASSERT_EQ(poses.size(), 8u);
    const auto& best = w->lastFrame()->snapshot->best_path;
    EXPECT_NEAR(poses.back().pose.x, best.back().pose.x, 1e-4);
    EXPECT_NEAR(poses.back().pose.y, best.back().pose.y, 1e-4);

    ASSERT_TRUE(exportVia("Export screenshot...", dir.filePath("shot.png")));
    const QImage shot(dir.filePath("shot.png"));
    ASSERT_FALSE(shot.isNull()) << "shot.png missing or not a PNG";
    EXPECT_EQ(shot.size(), w->mapView()->size());  // the views, without menus and docks

    // Cancelled: nothing written, no error.
    const auto before = QDir(dir.path()).entryList(QDir::Files).size();
    ASSERT_TRUE(exportVia("Export map PNG...", QString()));
    EXPECT_EQ(QDir(dir.path()).entryList(QDir::Files).size(), before);
    EXPECT_EQ(visibleErrorBox(w.get()), nullptr);

    // A folder that does not exist: the error dialog, not a crash.
    ASSERT_TRUE(exportVia("Export trajectory...", dir.filePath("missing/sub/path.txt")));
    ASSERT_TRUE(test::waitFor([&] { return visibleErrorBox(w.get()) != nullptr; }, 5000));
    EXPECT_TRUE(visibleErrorBox(w.get())->text().contains("missing/sub/path.txt"))
        << visibleErrorBox(w.get())->text().toStdString();
    visibleErrorBox(w.get())->close();
}

TEST(MainWindowFilesTest, SettingsComeBackInTheNextWindow) {
    QTemporaryDir settings_dir, export_dir;
    ASSERT_TRUE(settings_dir.isValid() && export_dir.isValid());
    test::ScopedSettings scoped(settings_dir.path());
    const QString aces = test::dataset("aces.clf.gz");
    const QString radish = QFileInfo(aces).absolutePath();
    std::string filter;
    QSize first_size;
    {
        auto w = showWindow(true);
        for (const auto& n : w->registry().names())
            if (n != run::kDefaultFilter) filter = n;  // a filter other than the default
        const QSize start_size = w->size();
        w->resize(1234, 1000);  // not the size a window starts at
        QTest::qWait(50);
        first_size = w->size();
        EXPECT_NE(first_size, start_size);
        openAndWait(*w, aces);
        stepTo(*w, 3);
        ASSERT_TRUE(w->filterPanel()->selectFilter(QString::fromStdString(filter)));
        w->filterPanel()->setParticles(17);
        w->filterPanel()->setSeed(4242);
        auto* speed = w->findChild<QComboBox*>("speedCombo");
        ASSERT_NE(speed, nullptr);
        speed->setCurrentIndex(speed->findText("x2"));
        auto seen = answerFileDialog(export_dir.filePath("first.png"));
        action(w.get(), "Export map PNG...")->trigger();
        ASSERT_TRUE(seen->found);
        EXPECT_EQ(seen->directory, radish);  // the first export starts next to the log
        ASSERT_TRUE(QFileInfo(export_dir.filePath("first.png")).isFile());
        w->close();
    }
    ASSERT_TRUE(QFileInfo(scoped.file()).isFile())
        << "no settings written to " << scoped.file().toStdString();

    auto w = showWindow(true);
    EXPECT_EQ(w->size(), first_size);
    ASSERT_EQ(w->recentFiles().size(), 1);
    EXPECT_EQ(w->recentFiles().front(), QFileInfo(aces).absoluteFilePath());
    EXPECT_EQ(w->filterPanel()->filterName().toStdString(), filter);
    const run::MapConfig c = w->filterPanel()->config();
    EXPECT_EQ(c.filter, filter);
    EXPECT_EQ(c.particles, 17u);
    EXPECT_EQ(c.seed, 4242u);
    EXPECT_EQ(w->findChild<QComboBox*>("speedCombo")->currentText(), "x2");
    // The last folder: File > Open starts in the log's folder, an export where the last went.
    auto open_seen = answerFileDialog(QString());
    action(w.get(), "&Open log...")->trigger();
    ASSERT_TRUE(open_seen->found);
    EXPECT_EQ(open_seen->directory, radish);
    auto export_seen = answerFileDialog(QString());
    action(w.get(), "Export map PNG...")->trigger();
    ASSERT_TRUE(export_seen->found);
    EXPECT_EQ(export_seen->directory, QFileInfo(export_dir.path()).absoluteFilePath());
    // The restored particles and seed are what a run uses.
    openAndWait(*w, aces);
    ASSERT_TRUE(w->lastFrame()->snapshot);
    EXPECT_EQ(w->lastFrame()->snapshot->particles.size(), 17u);
    test::screenshot(w.get(), "settings_restored");
    w->close();
}

TEST(MainWindowFilesTest, RecentFilesMostRecentFirstAtMostEight) {
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    QStringList logs;
    for (int i = 0; i < 10; ++i) {
        logs << dir.filePath(QString("log%1.clf.gz").arg(i));
        ASSERT_TRUE(QFile::copy(test::dataset("aces.clf.gz"), logs.back()));
    }
    auto w = showWindow(false);
    for (const QString& log : logs) openAndWait(*w, log);
    // Most recent first, at most 8: log9 .. log2.
    ASSERT_EQ(w->recentFiles().size(), 8);
    for (int i = 0; i < 8; ++i) EXPECT_EQ(w->recentFiles()[i], logs[9 - i]) << i;
    auto* menu = w->findChild<QMenu*>("recentMenu");
    ASSERT_NE(menu, nullptr);
    ASSERT_EQ(menu->actions().size(), 8);
    for (int i = 0; i < 8; ++i) EXPECT_EQ(menu->actions()[i]->text(), logs[9 - i]);

    // Picking an entry opens it and moves it to the top, without a duplicate.
    QAction* log5 = menu->actions()[4];
    ASSERT_EQ(log5->text(), logs[5]);
    log5->trigger();
    ASSERT_TRUE(test::waitFor([&] { return w->currentLog() == logs[5] && w->lastFrame(); }, 60000));
    ASSERT_EQ(w->recentFiles().size(), 8);
    EXPECT_EQ(w->recentFiles()[0], logs[5]);
    EXPECT_EQ(w->recentFiles()[1], logs[9]);
    EXPECT_EQ(w->recentFiles().count(logs[5]), 1);
    ASSERT_TRUE(test::waitFor([&] { return menu->actions().value(0)->text() == logs[5]; }, 5000));

    // An entry whose file was deleted: a clear dialog, and it leaves the list and the menu.
    ASSERT_TRUE(QFile::remove(logs[3]));
    QAction* log3 = nullptr;
    for (QAction* a : menu->actions())
        if (a->text() == logs[3]) log3 = a;
    ASSERT_NE(log3, nullptr);
    log3->trigger();
    ASSERT_TRUE(test::waitFor([&] { return visibleErrorBox(w.get()) != nullptr; }, 5000));
    QMessageBox* box = visibleErrorBox(w.get());
    EXPECT_TRUE(box->text().contains(logs[3])) << box->text().toStdString();
    EXPECT_TRUE(box->text().contains("removed")) << box->text().toStdString();
    test::screenshot(w.get(), "recent_file_deleted");
    EXPECT_EQ(w->recentFiles().size(), 7);
    EXPECT_FALSE(w->recentFiles().contains(logs[3]));
    ASSERT_TRUE(test::waitFor([&] { return menu->actions().size() == 7; }, 5000));
    for (QAction* a : menu->actions()) EXPECT_NE(a->text(), logs[3]);
    box->close();
    EXPECT_EQ(w->currentLog(), logs[5]);  // the open log is untouched
}

TEST(MainWindowFilesTest, MapImageShowsTheExportedGrid) {
    // The view's image is made by FrameRenderer's own fast classifier: it must show exactly the
    // exporter's grey levels (rasterizeMap), cropped to the known cells plus a 10-cell margin.
    auto w = showWindow(false);
    openAndWait(*w, test::dataset("intel.clf.gz"));
    w->runTo(300);
    ASSERT_TRUE(test::waitFor(
        [&] { return w->processedSteps() == 300 && !w->lastFrame()->playing; }, 240000));
    const FramePtr frame = w->mapView()->frame();
    ASSERT_TRUE(frame && frame->snapshot);
    EXPECT_FALSE(frame->snapshot->map) << "a view snapshot: the renderer drew its tiles";
    const auto shown_map = filter::mapOf(*frame->snapshot);
    ASSERT_TRUE(shown_map);
    const auto& grid = *shown_map;
    const exporter::GreyImage full = exporter::rasterizeMap(grid);
    const QImage& shown = frame->map_image;
    ASSERT_EQ(shown.format(), QImage::Format_Grayscale8);
    const double res = grid.resolution;
    EXPECT_NEAR(frame->map_resolution, res, 1e-6);  // MRPT keeps it as a float
    const int col0 = static_cast<int>(std::lround((frame->map_x_min - grid.x_min) / res));
    const int row0 = static_cast<int>(std::lround((grid.y_max - frame->map_y_max) / res));
    ASSERT_GE(col0, 0);
    ASSERT_GE(row0, 0);
    ASSERT_LE(col0 + shown.width(), full.width);
    ASSERT_LE(row0 + shown.height(), full.height);
    std::size_t mismatches = 0, known_outside = 0;
    int k_c0 = full.width, k_c1 = -1, k_r0 = full.height, k_r1 = -1;
    for (int r = 0; r < full.height; ++r) {
        for (int c = 0; c < full.width; ++c) {
            const std::uint8_t g = full.at(r, c);
            const bool inside =
                c >= col0 && c < col0 + shown.width() && r >= row0 && r < row0 + shown.height();
            if (inside) {
                mismatches += shown.constScanLine(r - row0)[c - col0] != g;
            } else {
                known_outside += g != exporter::kGreyUnknown;
            }
            if (g != exporter::kGreyUnknown) {
                k_c0 = std::min(k_c0, c);
                k_c1 = std::max(k_c1, c);
                k_r0 = std::min(k_r0, r);
                k_r1 = std::max(k_r1, r);
            }
        }
    }
    EXPECT_EQ(mismatches, 0u);
    EXPECT_EQ(known_outside, 0u);
    ASSERT_GE(k_c1, 0) << "nothing mapped after 300 steps";
    EXPECT_EQ(col0, std::max(0, k_c0 - 10));
    EXPECT_EQ(row0, std::max(0, k_r0 - 10));
    EXPECT_EQ(col0 + shown.width() - 1, std::min(full.width - 1, k_c1 + 10));
    EXPECT_EQ(row0 + shown.height() - 1, std::min(full.height - 1, k_r1 + 10));

    // Measured, not asserted: the renderer against the exporter's rasterizer on this grid.
    constexpr int kRuns = 10;
    QElapsedTimer clock;
    clock.start();
    for (int i = 0; i < kRuns; ++i) {
        Frame copy;
        copy.snapshot = frame->snapshot;
        FrameRenderer::render(copy);
    }
    const double render_ms = static_cast<double>(clock.nsecsElapsed()) / 1e6 / kRuns;
    clock.restart();
    for (int i = 0; i < kRuns; ++i) (void)exporter::rasterizeMap(grid);
    const double raster_ms = static_cast<double>(clock.nsecsElapsed()) / 1e6 / kRuns;
    std::printf(
        "intel step 300, %d x %d cells: FrameRenderer::render %.2f ms, rasterizeMap %.2f ms\n",
        full.width, full.height, render_ms, raster_ms);
    test::screenshot(w.get(), "intel_step300_map");
}

// The view redraws only the tiles that changed since the frame before (FrameRenderer::
// renderTiles): after seeking back, after another log and after a restart its image must be the
// one a full rendering of the same snapshot makes, pixel for pixel and placed the same.
TEST(MainWindowFilesTest, TheMapRedrawnTileByTileIsTheWholeMapRedrawn) {
    auto w = showWindow(false);
    const auto expectFullRendering = [&](const char* when) {
        ASSERT_TRUE(test::waitFor([&] { return w->lastFrame() && !w->lastFrame()->playing; }));
        const FramePtr frame = w->mapView()->frame();
        ASSERT_TRUE(frame && frame->snapshot && frame->snapshot->grid) << when;
        Frame full;
        full.snapshot = frame->snapshot;
        FrameRenderer::render(full);
        EXPECT_TRUE(frame->map_image == full.map_image)
            << when << ": " << frame->map_image.width() << " x " << frame->map_image.height()
            << " against " << full.map_image.width() << " x " << full.map_image.height();
        EXPECT_NEAR(frame->map_x_min, full.map_x_min, 1e-6) << when;
        EXPECT_NEAR(frame->map_y_max, full.map_y_max, 1e-6) << when;
    };
    openAndWait(*w, test::dataset("aces.clf.gz"));
    stepTo(*w, 60);
    expectFullRendering("aces, step 60");
    w->seekTo(25);
    ASSERT_TRUE(test::waitFor([&] { return w->processedSteps() == 25; }));
    expectFullRendering("aces, back at step 25");
    openAndWait(*w, test::dataset("intel.clf.gz"));
    stepTo(*w, 30);
    expectFullRendering("intel after aces, step 30");
    w->restartSession();
    ASSERT_TRUE(test::waitFor([&] { return w->lastFrame() && w->processedSteps() == 0; }));
    stepTo(*w, 3);
    expectFullRendering("intel restarted, step 3");
}
