#pragma once

// What every GUI test needs: one QApplication (created on first use, in the test thread),
// waiting on a condition while Qt's event loop runs, and screenshots into the build tree.

#include <QApplication>
#include <QDir>
#include <QString>
#include <QTest>
#include <QWidget>

#include <functional>

namespace rbpf::gui::test {

inline QApplication& app() {
    static int argc = 1;
    static char name[] = "gui_tests";
    static char* argv[] = {name, nullptr};
    static QApplication* instance = new QApplication(argc, argv);
    return *instance;
}

/// Runs the event loop until `done` holds or `timeout_ms` passes; returns `done()`.
inline bool waitFor(const std::function<bool()>& done, int timeout_ms = 30000) {
    return QTest::qWaitFor(done, timeout_ms);
}

/// Lets the widgets settle after a change of text or size: the layout requests and resizes it
/// posted, and those that these post in turn, are handled.
inline void settleLayout() {
    for (int i = 0; i < 3; ++i) QCoreApplication::processEvents();
}

/// Saves `widget` (its layout settled) as RBPF_GUI_SCREENSHOT_DIR/<name>.png; returns the path
/// (empty on failure).
inline QString screenshot(QWidget* widget, const QString& name) {
    settleLayout();
    QDir().mkpath(RBPF_GUI_SCREENSHOT_DIR);
    const QString path = QString(RBPF_GUI_SCREENSHOT_DIR) + "/" + name + ".png";
    return widget->grab().save(path, "PNG", 0) ? path : QString();  // 0: smallest file
}

inline QString dataset(const QString& name) {
    return QString(RBPF_DATASETS_DIR) + "/radish/" + name;
}

}  // namespace rbpf::gui::test
