// rbpf-studio: the desktop application. Usage: rbpf-studio [LOG]
#include "MainWindow.h"

#include <QApplication>
#include <QCommandLineParser>

int main(int argc, char** argv) {
    QApplication app(argc, argv);
    QApplication::setOrganizationName("rbpf-studio");
    QApplication::setApplicationName("rbpf-studio");
    QCommandLineParser parser;
    parser.setApplicationDescription(
        "RBPF Studio: 2D laser grid mapping with Rao-Blackwellized particle filters");
    parser.addHelpOption();
    parser.addPositionalArgument("log", "An MRPT rawlog or CARMEN log to open");
    QCommandLineOption plugin_path("plugin-path", "An extra folder of filter plugins", "dir");
    parser.addOption(plugin_path);
    parser.process(app);

    rbpf::gui::MainWindowOptions options;
    for (const QString& p : parser.values(plugin_path))
        options.plugin_paths.push_back(p.toStdString());
    rbpf::gui::MainWindow window(options);
    window.show();
    if (!parser.positionalArguments().isEmpty())
        window.openLog(parser.positionalArguments().front());
    return app.exec();
}
