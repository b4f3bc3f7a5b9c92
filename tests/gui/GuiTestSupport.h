#pragma once

// What every GUI test needs: one QApplication (created on first use, in the test thread),
// waiting on a condition while Qt's event loop runs, and screenshots into the build tree.

#include <QApplication>
#include <QDir>
#include <QString>
#include <QTest>
#include <QWidget>

#include <cstdio>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>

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

/// Writes aces' first 400 lines to `path` with the 11th ODOM line 1 km off: an odometry jump
/// the reader drops and names (or, with source.strict, refuses). Returns the jump's line (0 when
/// the log could not be read).
inline int writeAcesWithOdometryJump(const QString& path) {
    FILE* in =
        ::popen(("zcat '" + dataset("aces.clf.gz").toStdString() + "' | head -n 400").c_str(), "r");
    if (!in) return 0;
    std::ofstream out(path.toStdString());
    char buf[4096];
    int odom = 0, line_no = 0, jump_line = 0;
    while (std::fgets(buf, sizeof buf, in)) {
        std::string line(buf);
        ++line_no;
        if (line.rfind("ODOM ", 0) == 0 && ++odom == 11) {
            std::istringstream f(line);
            std::string tag, x;
            f >> tag >> x;
            line = "ODOM 1000.0" + line.substr(tag.size() + 1 + x.size());
            jump_line = line_no;
        }
        out << line;
    }
    ::pclose(in);
    return jump_line;
}

}  // namespace rbpf::gui::test
