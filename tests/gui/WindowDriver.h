#pragma once

// Driving a MainWindow the way the tests of issue 24 do: open a log and wait for its first
// frame, step one Step at a time, find the visible error box, and read the widgets that the
// window names (step counter, run status, inspector, compare label).

#include "GuiTestSupport.h"
#include "MainWindow.h"

#include <QFileInfo>
#include <QLabel>
#include <QMessageBox>
#include <QSize>

#include <gtest/gtest.h>

#include <memory>
#include <ostream>

/// QStrings in gtest's failure messages as text, not as arrays of 2-byte objects.
inline void PrintTo(const QString& s, std::ostream* os) { *os << '"' << s.toStdString() << '"'; }
inline void PrintTo(const QSize& s, std::ostream* os) { *os << s.width() << "x" << s.height(); }

namespace rbpf::gui::test {

inline MainWindowOptions windowOptions() {
    MainWindowOptions o;
    o.plugin_paths = {RBPF_PLUGIN_DIR};
    o.use_settings = false;
    return o;
}

inline std::unique_ptr<MainWindow> showWindow(const MainWindowOptions& o = windowOptions()) {
    app();
    auto w = std::make_unique<MainWindow>(o);
    w->show();
    EXPECT_TRUE(QTest::qWaitForWindowExposed(w.get()));
    return w;
}

/// Opens `path` and waits until its run's first frame (0 Steps) is shown.
inline void openAndWait(MainWindow& w, const QString& path) {
    w.openLog(path);
    ASSERT_TRUE(waitFor(
        [&] {
            return QFileInfo(w.currentLog()).absoluteFilePath() ==
                       QFileInfo(path).absoluteFilePath() &&
                   w.lastFrame() && w.processedSteps() == 0;
        },
        60000))
        << path.toStdString();
}

inline void stepTo(MainWindow& w, std::size_t n) {
    while (w.processedSteps() < n) {
        const std::size_t before = w.processedSteps();
        w.stepOnce();
        ASSERT_TRUE(waitFor([&] { return w.processedSteps() == before + 1; }))
            << "stuck at step " << before;
    }
}

inline QMessageBox* visibleErrorBox(QWidget* w) {
    for (QMessageBox* box : w->findChildren<QMessageBox*>())
        if (box->isVisible()) return box;
    return nullptr;
}

/// The text of the window's label named `name` ("stepLabel", "runStatus", "inspector",
/// "compareLabel"); "<none>" when there is no such label.
inline QString labelText(const MainWindow& w, const char* name) {
    const auto* label = w.findChild<QLabel*>(name);
    return label ? label->text() : QString("<none>");
}

}  // namespace rbpf::gui::test
