// rbpf-studio: the desktop application. Usage: rbpf-studio [LOG] [--config C.yaml]
// [--run-steps N] [--screenshot FILE] [--version]; with --screenshot it maps N steps (default 0),
// saves the window as FILE and exits (0; 2 when the log cannot be opened, with the message on
// stderr).
#include "FilterPanel.h"
#include "MainWindow.h"

#include <rbpf/plugin/Version.h>

#include <QApplication>
#include <QCommandLineParser>
#include <QCoreApplication>
#include <QTimer>

#include <clocale>
#include <cstdio>
#include <cstring>

int main(int argc, char** argv) {
    // Answered before Qt opens the display, so that it works on a machine without one.
    for (int i = 1; i < argc; ++i)
        if (!std::strcmp(argv[i], "--version") || !std::strcmp(argv[i], "-v")) {
            std::printf("rbpf-studio %s\n", RBPF_STUDIO_VERSION);
            return 0;
        }
    QCommandLineParser parser;
    parser.setApplicationDescription(
        "RBPF Studio: 2D laser grid mapping with Rao-Blackwellized particle filters");
    parser.addHelpOption();
    parser.addVersionOption();
    parser.addPositionalArgument("log", "An MRPT rawlog or CARMEN log to open");
    QCommandLineOption plugin_path("plugin-path", "An extra folder of filter plugins", "dir");
    QCommandLineOption run_steps("run-steps", "Play until N steps are mapped, then pause", "N");
    QCommandLineOption screenshot(
        "screenshot", "After --run-steps, save the window as FILE (PNG) and quit", "file");
    QCommandLineOption config(
        "config",
        "A map config (as rbpf map --config): its source and output options apply "
        "to every log, its filter settings fill the filter panel",
        "file.yaml");
    parser.addOption(config);
    parser.addOption(plugin_path);
    parser.addOption(run_steps);
    parser.addOption(screenshot);
    // --help, like --version, works without a display: Qt prints it and exits.
    for (int i = 1; i < argc; ++i)
        if (!std::strcmp(argv[i], "--help") || !std::strcmp(argv[i], "-h")) {
            QCoreApplication help(argc, argv);
            QCoreApplication::setApplicationName("rbpf-studio");
            QCoreApplication::setApplicationVersion(RBPF_STUDIO_VERSION);
            parser.process(help);
        }
    QApplication app(argc, argv);
    // QApplication sets the C library's locale from the environment. In a decimal-comma locale
    // (de_DE, fr_FR, ...) printf would then write "0,05" into map.yaml, the trajectories and the
    // other files the window writes, and strtod would stop at the '.' of a number. The files'
    // numbers are C's; the window's own text comes from Qt, which this leaves as it is.
    std::setlocale(LC_NUMERIC, "C");
    QApplication::setOrganizationName("rbpf-studio");
    QApplication::setApplicationName("rbpf-studio");
    QApplication::setApplicationVersion(RBPF_STUDIO_VERSION);
    parser.process(app);

    bool ok = true;
    const std::size_t steps =
        parser.isSet(run_steps) ? parser.value(run_steps).toULongLong(&ok) : 0;
    if (!ok) {
        std::fprintf(stderr, "rbpf-studio: option --run-steps: '%s' is not a count\n",
                     qPrintable(parser.value(run_steps)));
        return 1;
    }
    const QString shot = parser.value(screenshot);
    if (!shot.isEmpty() && parser.positionalArguments().isEmpty()) {
        std::fputs("rbpf-studio: --screenshot needs a LOG\n", stderr);
        return 1;
    }

    rbpf::gui::MainWindowOptions options;
    for (const QString& p : parser.values(plugin_path))
        options.plugin_paths.push_back(p.toStdString());
    if (parser.isSet(config)) {
        try {
            options.map.applyYamlFile(parser.value(config).toStdString());
        } catch (const std::exception& e) {
            std::fprintf(stderr, "rbpf-studio: %s\n", e.what());
            return 2;
        }
    }
    rbpf::gui::MainWindow window(options);
    if (parser.isSet(config)) {
        try {
            window.filterPanel()->showConfig(options.map);
        } catch (const std::exception& e) {
            std::fprintf(stderr, "rbpf-studio: %s: %s\n", qPrintable(parser.value(config)),
                         e.what());
            return 2;
        }
    }
    window.show();
    if (!shot.isEmpty()) {
        QObject::connect(&window, &rbpf::gui::MainWindow::errorShown, &app,
                         [](const QString& message) {
                             std::fprintf(stderr, "rbpf-studio: %s\n", qPrintable(message));
                             QApplication::exit(2);
                         });
        QObject::connect(&window, &rbpf::gui::MainWindow::frameShown, &app, [&] {
            const auto& f = window.lastFrame();
            if (!f || (f->processed < steps && !f->at_end) || f->playing) return;
            // The last frame is drawn: let the view repaint, then grab.
            QTimer::singleShot(100, &app, [&] {
                if (!window.grab().save(shot, "PNG")) {
                    std::fprintf(stderr, "rbpf-studio: cannot write %s\n", qPrintable(shot));
                    QApplication::exit(3);
                    return;
                }
                std::printf("%s\n", qPrintable(shot));
                QApplication::exit(0);
            });
        });
    }
    if (!parser.positionalArguments().isEmpty()) {
        // From inside the event loop, so an error can end it (QApplication::exit).
        const QString log = parser.positionalArguments().front();
        QTimer::singleShot(0, &window, [&window, log, steps] {
            window.openLog(log);
            if (steps > 0) window.runTo(steps);
        });
    }
    return app.exec();
}
