// The main window's Live menu: a live session (the simulated robot, or a Kobuki and a lidar
// from a live YAML config) runs through SessionWorker::openLive, so it is shown, stepped back
// through and exported like a log; the TeleopPad drives the base through the LiveSession.
#include "FilterPanel.h"
#include "MainWindow.h"
#include "MapView.h"
#include "PlotPanel.h"
#include "ScorePanel.h"
#include "SessionWorker.h"
#include "TeleopPad.h"

#include <rbpf/core/Errors.h>
#include <rbpf/live/LiveConfig.h>
#include <rbpf/live/LiveSession.h>
#include <rbpf/live/SimulatedRobot.h>

#include <QAction>
#include <QDateTime>
#include <QDir>
#include <QDockWidget>
#include <QFileDialog>
#include <QLabel>
#include <QMenuBar>
#include <QPlainTextEdit>
#include <QScrollArea>
#include <QSettings>
#include <QSlider>
#include <QStatusBar>
#include <QTimer>

namespace rbpf::gui {

namespace {
constexpr int kLiveStatusMs = 250;
}  // namespace

void MainWindow::buildLive() {
    qRegisterMetaType<std::shared_ptr<rbpf::live::LiveSession>>();
    teleop_ = new TeleopPad(this);
    teleop_->setObjectName("teleopPad");
    auto* d = new QDockWidget(tr("Teleoperation"), this);
    d->setObjectName("teleopDock");
    d->setWidget(scrollable(teleop_));
    addDockWidget(Qt::RightDockWidgetArea, d);
    connect(teleop_, &TeleopPad::drive, this, [this](double v, double w) {
        if (live_) live_->teleop(v, w);
    });
    connect(teleop_, &TeleopPad::released, this, [this] {
        if (live_) live_->stopBase();
    });

    QMenu* menu = menuBar()->addMenu(tr("&Live"));
    start_sim_action_ =
        menu->addAction(tr("Start &simulated robot"), this, &MainWindow::startSimulatedRobot);
    start_sim_action_->setObjectName("startSimulatedRobot");
    connect_action_ = menu->addAction(tr("&Connect robot from config..."), this, [this] {
        const QString p = QFileDialog::getOpenFileName(
            this, tr("Live config"), QString(), tr("Live config (*.yaml *.yml);;All files (*)"),
            nullptr, QFileDialog::DontUseNativeDialog);
        if (!p.isEmpty()) connectRobot(p);
    });
    connect_action_->setObjectName("connectRobot");
    tour_action_ = menu->addAction(tr("Drive the simulated &tour"), this, &MainWindow::driveTour);
    tour_action_->setObjectName("driveTour");
    stop_live_action_ =
        menu->addAction(tr("S&top live session"), this, &MainWindow::stopLive, tr("Ctrl+T"));
    stop_live_action_->setObjectName("stopLive");
    menu->addSeparator();
    menu->addAction(d->toggleViewAction());

    live_status_ = new QTimer(this);
    live_status_->setInterval(kLiveStatusMs);
    connect(live_status_, &QTimer::timeout, this, &MainWindow::updateLiveStatus);

    connect(worker_, &SessionWorker::liveStarted, this, &MainWindow::onLiveStarted);
    connect(worker_, &SessionWorker::liveFinished, this, &MainWindow::onLiveFinished);
    connect(worker_, &SessionWorker::error, this, &MainWindow::onLiveFailed);
    updateLiveActions();
}

void MainWindow::updateLiveActions() {
    const bool running = live_ != nullptr || live_starting_;
    start_sim_action_->setEnabled(!running);
    connect_action_->setEnabled(!running);
    stop_live_action_->setEnabled(running);
    tour_action_->setEnabled(live_ && live_->simulator());
}

QString MainWindow::newLiveFolder() const {
    QString root = options_.live_output_root;
    if (root.isEmpty() && options_.use_settings)
        root = QSettings().value("live/outputRoot").toString();
    if (root.isEmpty()) root = QDir::home().filePath("rbpf-live");
    // One folder per session, never reused: a recording is never overwritten.
    const QString stamp = QDateTime::currentDateTime().toString("yyyyMMdd-HHmmss");
    QString dir = QDir(root).filePath(stamp);
    for (int i = 2; QDir(dir).exists(); ++i)
        dir = QDir(root).filePath(stamp + "-" + QString::number(i));
    return dir;
}

void MainWindow::startLive(const live::LiveConfig& config) {
    if (live_ || live_starting_) {
        showError(tr("A live session is running: stop it first (Live > Stop live session)."));
        return;
    }
    // The run maps with what the filter panel shows (a config file's settings were put there).
    auto shared = std::make_shared<live::LiveConfig>(config);
    try {
        shared->map = filter_panel_->config(config.map);
    } catch (const std::exception& e) {
        showError(QString::fromStdString(e.what()));
        return;
    }
    filter_panel_->markApplied();
    stopCompare();
    // The log shown stays until the devices answer (onLogOpened then clears the views and takes
    // the new session's id): a start that fails leaves it as it was.
    const quint64 session = ++next_session_;
    const QString dir = newLiveFolder();
    live_starting_ = true;
    updateLiveActions();
    summary_->setPlainText(tr("Connecting (%1)...\nRecording to %2")
                               .arg(config.simulated ? tr("simulated robot") : tr("hardware"))
                               .arg(dir));
    step_label_->setText(tr("connecting..."));
    QMetaObject::invokeMethod(
        worker_,
        [w = worker_, shared = std::shared_ptr<const live::LiveConfig>(shared), dir, session] {
            w->openLive(shared, dir, session);
        },
        Qt::QueuedConnection);
}

void MainWindow::startSimulatedRobot() {
    live::LiveConfig c;
    c.simulated = true;
    c.map = options_.map;
    startLive(c);
}

void MainWindow::connectRobot(const QString& config_path) {
    live::LiveConfig c;
    try {
        // As `rbpf live CONFIG` reads it: its filter settings are shown in the filter panel
        // and run.
        c.applyYamlFile(config_path.toStdString());
        filter_panel_->showConfig(c.map);
    } catch (const std::exception& e) {
        showError(QString::fromStdString(e.what()));
        return;
    }
    startLive(c);
}

void MainWindow::driveTour() {
    if (!live_) return;
    try {
        live_->startTour();
    } catch (const std::exception& e) {
        showError(QString::fromStdString(e.what()));
    }
}

void MainWindow::stopLive() {
    if (live_) {
        teleop_->deactivate();
        live_->stopBase();
        worker_->setLiveStopReason("stopped by the user");
        live_->requestStop();  // unblocks the worker if it waits for a Step
        // The worker maps what is queued, then writes the folder (also when paused).
        QMetaObject::invokeMethod(worker_, &SessionWorker::endLive, Qt::QueuedConnection);
    } else if (live_starting_) {
        worker_->cancelLive();
    }
}

void MainWindow::endLiveForShutdown() {
    // A key or pad button still held would be let go while QWidget's destructor hides the
    // window, after this class's members (the live session among them) are gone: stop the base
    // now, and hear nothing more from the pad.
    teleop_->deactivate();
    teleop_->disconnect(this);
    // A live source may be waiting for a device: end it so the worker can finish.
    if (worker_) {
        worker_->setLiveStopReason("window closed");
        worker_->cancelLive();
    }
    if (live_) live_->requestStop();
}

void MainWindow::onLiveStarted(std::shared_ptr<live::LiveSession> session) {
    live_ = std::move(session);
    live_starting_ = false;
    live_dir_ = QString::fromStdString(live_->rawlogPath());
    live_dir_.chop(static_cast<int>(qstrlen("/live.rawlog")));
    const live::TeleopLimits& t = live_->config().teleop;
    teleop_->activate(t.max_linear, t.max_angular);
    live_status_->start();
    updateLiveActions();
    updateLiveStatus();
}

void MainWindow::onLiveFinished(const QString& dir, const QString& message) {
    teleop_->deactivate();
    live_status_->stop();
    live_.reset();
    live_starting_ = false;
    // What was recorded is a log of its own now: its length is every Step the source gave.
    total_scans_ = cache_ ? cache_->cached() : 0;
    slider_->blockSignals(true);
    slider_->setMaximum(static_cast<int>(total_scans_));
    slider_->blockSignals(false);
    updateStepLabel();
    last_live_dir_ = dir;
    teleop_->setStatus(message);
    statusBar()->showMessage(message, 30000);
    summary_->appendPlainText("\n" + message);
    updateLiveActions();
    emit liveFinished(dir, message);
}

void MainWindow::onLiveFailed() {
    // openLive() failed before the session started (the error dialog says why).
    if (!live_starting_) return;
    live_starting_ = false;
    summary_->setPlainText(log_summary_);  // it said "Connecting ..."
    if (last_frame_)
        updateStepLabel();
    else
        step_label_->setText(tr("no log"));
    updateLiveActions();
}

void MainWindow::updateLiveStatus() {
    if (!live_) return;
    const auto ks = live_->base().status();
    const auto ls = live_->lidar().status();
    const auto ss = live_->sourceStats();
    QString text = tr("kobuki %1, battery %2 V (%3 %)%4\nlidar %5, %6 scans\n"
                      "recorded %7 steps to %8")
                       .arg(live::toString(ks.link))
                       .arg(ks.battery.voltage, 0, 'f', 1)
                       .arg(ks.battery.percent, 0, 'f', 0)
                       .arg(ks.safety.motion_blocked    ? tr(", WHEEL DROP: motion refused")
                            : ks.safety.forward_blocked ? tr(", BUMPER/CLIFF: forward refused")
                                                        : QString())
                       .arg(live::toString(ls.link))
                       .arg(ls.scans)
                       .arg(ss.steps_recorded)
                       .arg(QString::fromStdString(live_->rawlogPath()));
    if (!ks.last_error.empty() && ks.link != live::LinkStatus::Connected)
        text += tr("\nkobuki: %1").arg(QString::fromStdString(ks.last_error));
    if (!ls.last_error.empty() && ls.link != live::LinkStatus::Connected)
        text += tr("\nlidar: %1").arg(QString::fromStdString(ls.last_error));
    if (live_->simulator() && live_->tourFinished()) text += tr("\ntour complete");
    teleop_->setStatus(text);
}

}  // namespace rbpf::gui
