#include "MainWindow.h"

#include "FilterPanel.h"
#include "MapView.h"
#include "PlotPanel.h"
#include "ScorePanel.h"
#include "WrappingLabel.h"

#include <rbpf/core/Errors.h>
#include <rbpf/eval/Ate.h>
#include <rbpf/export/MapImage.h>
#include <rbpf/export/TrajectoryWriter.h>
#include <rbpf/live/LiveSession.h>

#include <QAction>
#include <QApplication>
#include <QCloseEvent>
#include <QComboBox>
#include <QDateTime>
#include <QDir>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QLabel>
#include <QMenu>
#include <QMessageBox>
#include <QMimeData>
#include <QPlainTextEdit>
#include <QScreen>
#include <QSettings>
#include <QSlider>
#include <QSplitter>
#include <QStandardPaths>
#include <QStatusBar>
#include <QThread>
#include <QTimer>
#include <QUrl>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace rbpf::gui {

namespace {

/// `path` without a log's extensions: aces.clf.gz -> aces, run.rawlog -> run.
QString withoutLogExtensions(QString path) {
    for (const char* ext : {".gz", ".clf", ".log", ".rawlog"})
        if (path.endsWith(ext)) path.chop(static_cast<int>(qstrlen(ext)));
    return path;
}
constexpr int kMaxRecent = 8;
constexpr qint64 kScoreIntervalMs = 500;

std::shared_ptr<const plugin::FilterRegistry> discoverFilters(const MainWindowOptions& o,
                                                              QStringList& warnings) {
    try {
        auto r = std::make_shared<plugin::FilterRegistry>(
            plugin::FilterRegistry::discover(o.plugin_paths));
        for (const auto& d : r->diagnostics()) warnings << QString::fromStdString(d.message);
        return r;
    } catch (const std::exception& e) {
        warnings << QString::fromStdString(e.what());
        return std::make_shared<plugin::FilterRegistry>(plugin::FilterRegistry::discover());
    }
}

/// The size a window starts at: 1280 x 720, or 90 % of the screen's available area where that
/// is smaller (a 1366 x 768 laptop with its panel).
QSize startSize(const QScreen* screen) {
    const QSize preferred(1280, 720);
    return screen ? preferred.boundedTo(screen->availableGeometry().size() * 0.9) : preferred;
}

QString originName(filter::ParticleOrigin o) {
    switch (o) {
        case filter::ParticleOrigin::Proposal:
            return "proposal";
        case filter::ParticleOrigin::Copy:
            return "copy (resampled)";
        case filter::ParticleOrigin::Crossover:
            return "crossover";
        case filter::ParticleOrigin::Mutation:
            return "mutation";
        case filter::ParticleOrigin::Move:
            return "move";
    }
    return "?";
}

QString className(filter::WeightClass c) {
    switch (c) {
        case filter::WeightClass::None:
            return "none";
        case filter::WeightClass::High:
            return "high";
        case filter::WeightClass::Medium:
            return "medium";
        case filter::WeightClass::Low:
            return "low";
    }
    return "?";
}

/// Starts `worker` in a new thread; the thread deletes it when it finishes.
QThread* startWorker(SessionWorker* worker, QObject* parent) {
    auto* thread = new QThread(parent);
    worker->moveToThread(thread);
    QObject::connect(thread, &QThread::finished, worker, &QObject::deleteLater);
    thread->start();
    return thread;
}

void stopWorker(SessionWorker*& worker, QThread*& thread) {
    if (!thread) return;
    QMetaObject::invokeMethod(worker, &SessionWorker::shutdown, Qt::BlockingQueuedConnection);
    thread->quit();
    thread->wait();
    delete thread;
    thread = nullptr;
    worker = nullptr;
}
// The selected particle's proposal at its last update (ALGORITHM.md E5-E9), for the inspector.
QString proposalText(const filter::ProposalView& q) {
    QString t;
    if (std::isfinite(q.alpha))
        t += QObject::tr("\nalpha (motion share) %1").arg(q.alpha, 0, 'f', 3);
    if (std::isfinite(q.match_quality))
        t += QObject::tr("\nmatch quality %1%2")
                 .arg(q.match_quality, 0, 'f', 3)
                 .arg(q.match_failed ? QObject::tr(" (failed: motion model used)") : QString());
    if (q.has_match)
        t += QObject::tr("\nmatch x_hat (%1, %2) m, %3 deg; K grid +-%4 m, +-%5 deg (cyan)")
                 .arg(q.match.x, 0, 'f', 3)
                 .arg(q.match.y, 0, 'f', 3)
                 .arg(q.match.theta * 180.0 / M_PI, 0, 'f', 1)
                 .arg(q.region_linear, 0, 'f', 3)
                 .arg(q.region_angular * 180.0 / M_PI, 0, 'f', 1);
    if (q.has_gaussian)
        t += QObject::tr("\nGaussian mu (%1, %2) m, %3 deg; sigma %4 m, %5 m, %6 deg (orange)")
                 .arg(q.mean.x, 0, 'f', 3)
                 .arg(q.mean.y, 0, 'f', 3)
                 .arg(q.mean.theta * 180.0 / M_PI, 0, 'f', 1)
                 .arg(std::sqrt(std::max(0.0, q.cov[0])), 0, 'f', 4)
                 .arg(std::sqrt(std::max(0.0, q.cov[4])), 0, 'f', 4)
                 .arg(std::sqrt(std::max(0.0, q.cov[8])) * 180.0 / M_PI, 0, 'f', 2);
    return t;
}

}  // namespace

MainWindow::MainWindow(const MainWindowOptions& options, QWidget* parent)
    : QMainWindow(parent), options_(options) {
    qRegisterMetaType<rbpf::gui::FramePtr>();
    qRegisterMetaType<rbpf::gui::SessionConfig>();
    qRegisterMetaType<rbpf::run::MapConfig>();
    qRegisterMetaType<std::shared_ptr<rbpf::run::StepCache>>();
    setWindowTitle(tr("RBPF Studio"));
    setAcceptDrops(true);
    QStringList warnings;
    registry_ = discoverFilters(options_, warnings);

    map_view_ = new MapView(this);
    map_view_->setObjectName("mapView");
    views_ = new QSplitter(Qt::Horizontal, this);
    views_->addWidget(map_view_);
    auto* central = new QWidget(this);
    auto* layout = new QVBoxLayout(central);
    layout->setContentsMargins(2, 2, 2, 2);
    layout->addWidget(views_, 1);
    setCentralWidget(central);
    buildTransport();
    layout->addWidget(slider_->parentWidget());
    buildDocks();
    buildActions();

    status_cursor_ = new QLabel(this);
    status_run_ = new QLabel(this);
    status_run_->setObjectName("runStatus");
    statusBar()->addWidget(status_run_, 1);
    statusBar()->addPermanentWidget(status_cursor_);
    connect(map_view_, &MapView::cursorMoved, this, [this](double x, double y) {
        status_cursor_->setText(tr("x %1 m  y %2 m").arg(x, 0, 'f', 2).arg(y, 0, 'f', 2));
    });
    connect(map_view_, &MapView::particleClicked, this, &MainWindow::onParticleClicked);

    worker_ = new SessionWorker(registry_, options_.checkpoint_every);
    connect(worker_, &SessionWorker::frameReady, this, &MainWindow::onFrame);
    connect(worker_, &SessionWorker::logOpened, this, &MainWindow::onLogOpened);
    connect(worker_, &SessionWorker::inputWarning, this, &MainWindow::onInputWarning);
    connect(worker_, &SessionWorker::sessionOpened, this, &MainWindow::onSessionOpened);
    connect(worker_, &SessionWorker::sessionSaved, this, [this](const QString& path, quint64 n) {
        statusBar()->showMessage(tr("Session saved at step %1: %2").arg(n).arg(path), 10000);
        emit sessionSaved(path, n);
    });
    connect(worker_, &SessionWorker::error, this, &MainWindow::showError);
    connect(worker_, &SessionWorker::playingChanged, this, [this](bool p) {
        playing_ = p;
        play_action_->setText(p ? tr("Pause") : tr("Play"));
        updateStatus();
    });
    thread_ = startWorker(worker_, this);
    buildLive();

    resize(startSize(screen()));
    if (options_.use_settings) {
        QSettings s;
        restoreGeometry(s.value("window/geometry").toByteArray());
        restoreState(s.value("window/state").toByteArray());
        // A size saved on a larger screen is brought within this one.
        if (screen() && !isMaximized() && !isFullScreen())
            resize(size().boundedTo(screen()->availableGeometry().size()));
        recent_ = s.value("recent").toStringList().mid(0, kMaxRecent);
        filter_panel_->selectFilter(s.value("filter/name", run::kDefaultFilter).toString());
        filter_panel_->setParticles(s.value("filter/particles", 30).toInt());
        filter_panel_->setSeed(s.value("filter/seed", 1).toInt());
        const int speed = speed_->findData(s.value("run/speed", 0.0).toDouble());
        if (speed >= 0) speed_->setCurrentIndex(speed);  // also tells the worker
    }
    updateRecentMenu();
    updateThreshold();
    updateStatus();
    if (!warnings.isEmpty()) summary_->setPlainText(tr("Plugin warnings:\n") + warnings.join("\n"));
}

MainWindow::~MainWindow() {
    endLiveForShutdown();
    stopWorker(compare_worker_, compare_thread_);
    stopWorker(worker_, thread_);
}

QString MainWindow::exportFolder() const {
    // Where the last export went, else the log's folder, else Documents, else home: the first
    // that can be written (a shared log folder often cannot).
    QStringList candidates;
    if (options_.use_settings) candidates << QSettings().value("exportDir").toString();
    if (!log_path_.isEmpty()) candidates << QFileInfo(log_path_).absolutePath();
    candidates << QStandardPaths::writableLocation(QStandardPaths::DocumentsLocation)
               << QDir::homePath() << QDir::tempPath();
    for (const QString& dir : candidates)
        if (!dir.isEmpty() && QFileInfo(dir).isDir() && QFileInfo(dir).isWritable()) return dir;
    return QDir::tempPath();
}

QString MainWindow::askSavePath(const QString& title, const QString& filter, const QString& what) {
    // The log's name (without its extensions) and the step shown, then what is saved.
    const QString base = withoutLogExtensions(QFileInfo(log_path_).fileName());
    QString name =
        base.isEmpty() ? what : QString("%1-step-%2-%3").arg(base).arg(processedSteps()).arg(what);
    // Qt's own dialog, not the platform's: the same on every desktop, and tests can drive it.
    QFileDialog dialog(this, title, exportFolder(), filter);
    dialog.setOption(QFileDialog::DontUseNativeDialog);
    dialog.setAcceptMode(QFileDialog::AcceptSave);
    dialog.setDefaultSuffix(QFileInfo(what).suffix());
    dialog.selectFile(name);
    if (dialog.exec() != QDialog::Accepted || dialog.selectedFiles().isEmpty()) return {};
    QString p = dialog.selectedFiles().front();
    if (QFileInfo(p).suffix().isEmpty()) p += "." + QFileInfo(what).suffix();
    if (options_.use_settings) QSettings().setValue("exportDir", QFileInfo(p).path());
    return p;
}

void MainWindow::showError(const QString& message) {
    // Non-blocking, window-modal: the application keeps running and tests can find the box.
    auto* box =
        new QMessageBox(QMessageBox::Critical, tr("RBPF Studio"), message, QMessageBox::Ok, this);
    box->setObjectName("errorBox");
    box->setAttribute(Qt::WA_DeleteOnClose);
    box->open();
    statusBar()->showMessage(message, 10000);
    if (!last_frame_) step_label_->setText(tr("no log"));
    emit errorShown(message);
}

void MainWindow::stopCompare() {
    stopWorker(compare_worker_, compare_thread_);
    ++compare_session_;  // a frame of it still queued is dropped
    compare_frame_.reset();
    plots_->setCompare({});
    if (compare_view_) {
        delete compare_view_;
        compare_view_ = nullptr;
    }
    map_view_->setCaption({});
    compare_label_->setText(tr("No comparison running."));
}

void MainWindow::clearViewsForNewLog() {
    last_frame_.reset();
    seeking_to_.reset();
    plots_->reset();
    scores_->clear();
    map_view_->setReference({});
    clearInspector();
}

void MainWindow::clearInspector() {
    inspected_.reset();
    map_view_->clearSelection();
    inspector_->setText(tr("Click a particle in the map."));
}

void MainWindow::openLog(const QString& path) {
    if (!QFileInfo(path).isFile()) {
        showError(tr("%1: no such file").arg(path));
        return;
    }
    SessionConfig config;
    try {
        config.map = filter_panel_->config(options_.map);
    } catch (const std::exception& e) {
        showError(QString::fromStdString(e.what()));
        return;
    }
    filter_panel_->markApplied();
    // The old log stays shown, and running in the worker, until the new one has been read
    // (onLogOpened): a file that cannot be opened leaves everything as it was.
    config.session = ++next_session_;
    statusBar()->showMessage(tr("Reading %1 ...").arg(path));
    QMetaObject::invokeMethod(
        worker_, [w = worker_, path, config] { w->openLog(path, config); }, Qt::QueuedConnection);
}

void MainWindow::openSession(const QString& path) {
    if (!QFileInfo(path).isFile()) {
        showError(tr("%1: no such file").arg(path));
        return;
    }
    const quint64 session = ++next_session_;
    statusBar()->showMessage(tr("Opening session %1 ...").arg(path));
    QMetaObject::invokeMethod(
        worker_, [w = worker_, path, session] { w->openSession(path, session); },
        Qt::QueuedConnection);
}

void MainWindow::saveSession(const QString& path) {
    QMetaObject::invokeMethod(
        worker_, [w = worker_, path] { w->saveSession(path); }, Qt::QueuedConnection);
}

void MainWindow::onSessionOpened(const QString& path, const run::MapConfig& config, quint64 steps) {
    try {
        filter_panel_->showConfig(config);
    } catch (const std::exception& e) {
        showError(QString::fromStdString(e.what()));
    }
    filter_panel_->markApplied();
    statusBar()->showMessage(
        tr("Session %1: %2 at step %3").arg(path, QFileInfo(log_path_).fileName()).arg(steps),
        10000);
}

void MainWindow::onLogOpened(const QString& path, const QString& summary, quint64 scans,
                             std::shared_ptr<run::StepCache> cache, quint64 session) {
    stopCompare();
    clearViewsForNewLog();
    // A restart asked for while the log was read has the larger id, and is the run to show.
    session_ = std::max(session_, session);
    statusBar()->clearMessage();
    log_path_ = path;
    total_scans_ = scans;
    cache_ = std::move(cache);
    summary_->setPlainText(summary);
    log_summary_ = summary;
    input_warnings_ = 0;
    slider_->blockSignals(true);
    slider_->setRange(0, static_cast<int>(scans));
    slider_->setValue(0);
    slider_->blockSignals(false);
    setWindowTitle(tr("RBPF Studio - %1").arg(QFileInfo(path).fileName()));
    addRecent(path);
    if (options_.use_settings) QSettings().setValue("lastDir", QFileInfo(path).path());
    // Ground truth next to the log (the radish layout: NAME.clf.gz, NAME.ref.txt, NAME.relations).
    const QString base = withoutLogExtensions(path);
    if (QFileInfo(base + ".ref.txt").isFile()) loadReference(base + ".ref.txt");
    if (QFileInfo(base + ".relations").isFile()) loadRelations(base + ".relations");
}

void MainWindow::onInputWarning(const QString& message) {
    // Only the open log's (a warning of the one before can still be queued).
    if (log_path_.isEmpty() || !message.startsWith(log_path_ + ":")) return;
    if (input_warnings_++ == 0)
        log_summary_ += tr("\n\nInput warnings (handled as the log was read):");
    log_summary_ += "\n" + message;
    summary_->setPlainText(log_summary_);
    statusBar()->showMessage(tr("%n input warning(s) in %1: see Log summary", "", input_warnings_)
                                 .arg(QFileInfo(log_path_).fileName()),
                             10000);
}

void MainWindow::loadReference(const QString& path) {
    try {
        scores_->loadReference(path);
    } catch (const std::exception& e) {
        showError(QString::fromStdString(e.what()));
    }
}

void MainWindow::loadRelations(const QString& path) {
    try {
        scores_->loadRelations(path);
    } catch (const std::exception& e) {
        showError(QString::fromStdString(e.what()));
    }
}

void MainWindow::onFrame(const FramePtr& frame) {
    if (frame->session != session_) {  // queued before a restart or a new log
        worker_->acknowledgeFrame();
        return;
    }
    const bool force = !frame->playing;
    last_frame_ = frame;
    if (seeking_to_ && (frame->processed == *seeking_to_ || frame->at_end)) seeking_to_.reset();
    ++frames_shown_;
    map_view_->setFrame(frame);
    plots_->addFrame(*frame, force);
    const qint64 now = QDateTime::currentMSecsSinceEpoch();
    // A simulated live session is scored against the simulator's ground truth as it drives.
    // Its true poses are taken at the times of the best path's poses (as ground-truth.txt is).
    if (live_ && live_->simulator() && frame->snapshot &&
        (force || now - last_score_ms_ > kScoreIntervalMs)) {
        const std::vector<TimedPose> truth = live_->groundTruth();
        std::vector<TimedPose> at_steps;
        at_steps.reserve(frame->snapshot->best_path.size());
        for (const auto& p : frame->snapshot->best_path)
            at_steps.push_back({p.t, live::poseAt(truth, p.t)});
        scores_->setReference(std::move(at_steps), tr("the simulator's ground truth"));
    }
    if (scores_->hasReference() && frame->snapshot &&
        (force || now - last_score_ms_ > kScoreIntervalMs)) {
        scores_->score(frame->snapshot->best_path);
        map_view_->setReference(scores_->alignedReference());
        plots_->setReferenceErrors(scores_->ate());
        last_score_ms_ = now;
    }
    const double t_s = static_cast<double>(now) / 1000.0;
    if (t_s - rate_window_start_s_ >= 1.0) {
        scans_per_s_ = frame->processed >= rate_window_steps_
                           ? static_cast<double>(frame->processed - rate_window_steps_) /
                                 (t_s - rate_window_start_s_)
                           : 0.0;
        if (rate_window_start_s_ == 0.0) scans_per_s_ = 0.0;
        rate_window_start_s_ = t_s;
        rate_window_steps_ = frame->processed;
    }
    slider_->blockSignals(true);
    if (live_)
        slider_->setMaximum(std::max(slider_->maximum(), static_cast<int>(frame->processed)));
    slider_->setValue(static_cast<int>(frame->processed));
    slider_->blockSignals(false);
    updateStepLabel();
    if (inspected_) onParticleClicked(static_cast<int>(*inspected_));
    if (compare_worker_) {
        // Lockstep: the comparison follows the main run's step.
        QMetaObject::invokeMethod(
            compare_worker_, [w = compare_worker_, k = frame->processed] { w->seek(k); },
            Qt::QueuedConnection);
    }
    updateStatus();
    worker_->acknowledgeFrame();
    emit frameShown();
}

void MainWindow::onCompareFrame(const FramePtr& frame) {
    if (frame->session != compare_session_) return;  // of a comparison since stopped
    compare_frame_ = frame;
    const QString right = QString::fromStdString(filter_panel_->compareConfig().filter);
    if (compare_view_) compare_view_->setFrame(frame);
    plots_->addCompareFrame(*frame);
    QString text = tr("Left: %1 at step %2\nRight: %3 at step %4\n")
                       .arg(filter_panel_->filterName())
                       .arg(processedSteps())
                       .arg(right)
                       .arg(frame->processed);
    if (scores_->hasReference() && frame->snapshot && last_frame_ && last_frame_->snapshot) {
        const auto left_ate =
            eval::computeAte(last_frame_->snapshot->best_path, scores_->reference());
        const auto right_ate = eval::computeAte(frame->snapshot->best_path, scores_->reference());
        // Before the first matched pose there is no ATE to show (not "nan").
        const auto rmse = [](const eval::AteResult& a) {
            return a.matched > 0 && std::isfinite(a.rmse) ? QString::number(a.rmse, 'f', 3) + " m"
                                                          : QString("-");
        };
        text += tr("ATE RMSE: left %1, right %2").arg(rmse(left_ate), rmse(right_ate));
        if (compare_view_ && right_ate.matched > 0) {
            const Pose2 inv = right_ate.alignment.inverse();
            std::vector<TimedPose> aligned;
            aligned.reserve(scores_->reference().size());
            for (const auto& p : scores_->reference()) aligned.push_back({p.t, inv.oplus(p.pose)});
            compare_view_->setReference(std::move(aligned));
        }
    }
    compare_label_->setText(text);
    if (compare_worker_) compare_worker_->acknowledgeFrame();
}

void MainWindow::onParticleClicked(int index) {
    if (index < 0) {
        clearInspector();
        return;
    }
    inspected_ = static_cast<std::size_t>(index);
    if (!last_frame_ || !last_frame_->snapshot) return;
    const auto& ps = last_frame_->snapshot->particles;
    if (static_cast<std::size_t>(index) >= ps.size()) {
        inspector_->setText(tr("Particle %1 is gone.").arg(index));
        return;
    }
    const auto& p = ps[static_cast<std::size_t>(index)];
    inspector_->setText(
        tr("particle %1%2\npose x %3 m, y %4 m, theta %5 deg\nweight %6, ancestor %7\n"
           "origin %8, class %9")
            .arg(index)
            .arg(static_cast<std::size_t>(index) == last_frame_->snapshot->best_index
                     ? tr(" (best)")
                     : QString())
            .arg(p.pose.x, 0, 'f', 3)
            .arg(p.pose.y, 0, 'f', 3)
            .arg(p.pose.theta * 180.0 / M_PI, 0, 'f', 1)
            .arg(p.weight, 0, 'g', 4)
            .arg(p.ancestor)
            .arg(originName(p.origin))
            .arg(className(p.weight_class)) +
        proposalText(p.proposal));
}

QString MainWindow::inspectorText() const { return inspector_->text(); }
QString MainWindow::summaryText() const { return summary_->toPlainText(); }

void MainWindow::updateStepLabel() {
    const FramePtr& f = last_frame_;
    if (!f) return;
    const double t0 =
        f->snapshot && !f->snapshot->odometry.empty() ? f->snapshot->odometry.front().t : 0.0;
    step_label_->setText(tr("step %1 / %2   t = %3 s")
                             .arg(f->processed)
                             .arg(live_ ? tr("live") : QString::number(total_scans_))
                             .arg(f->step ? f->step->timestamp - t0 : 0.0, 0, 'f', 1));
}

void MainWindow::updateStatus() {
    QString s = playing_ ? tr("playing") : tr("paused");
    if (seeking_to_) {
        s += tr("   seeking to step %1 ...").arg(*seeking_to_);
    } else if (last_frame_) {
        s += tr("   step %1").arg(last_frame_->processed);
        if (last_frame_->snapshot)
            s += tr("   particles %1").arg(last_frame_->snapshot->particles.size());
        if (playing_) s += tr("   %1 scans/s").arg(scans_per_s_, 0, 'f', 1);
        s += tr("   map memory %1 MB").arg(last_frame_->memory.map_bytes_total / 1e6, 0, 'f', 1);
        if (last_frame_->at_end) s += tr("   (end of log)");
    }
    status_run_->setText(s);
}

void MainWindow::updateThreshold() {
    try {
        const ParamSet params = filter_panel_->params();
        double beta = 0.0;
        if (params.values().count("beta")) beta = params.getDouble("beta");
        plots_->setThreshold(beta * static_cast<double>(filter_panel_->compareConfig().particles));
    } catch (const std::exception&) {
        plots_->setThreshold(0.0);
    }
}

void MainWindow::addRecent(const QString& path) {
    const QString abs = QFileInfo(path).absoluteFilePath();
    recent_.removeAll(abs);
    recent_.prepend(abs);
    while (recent_.size() > kMaxRecent) recent_.removeLast();
    if (options_.use_settings) QSettings().setValue("recent", recent_);
    updateRecentMenu();
}

void MainWindow::updateRecentMenu() {
    recent_menu_->clear();
    for (const QString& p : recent_) recent_menu_->addAction(p, this, [this, p] { openRecent(p); });
    recent_menu_->setEnabled(!recent_.isEmpty());
}

void MainWindow::openRecent(const QString& path) {
    if (QFileInfo(path).isFile()) {
        openLog(path);
        return;
    }
    recent_.removeAll(path);
    if (options_.use_settings) QSettings().setValue("recent", recent_);
    // Rebuilt later: this runs inside the triggered() of an action that clear() deletes.
    QTimer::singleShot(0, this, [this] { updateRecentMenu(); });
    showError(tr("%1 no longer exists. It has been removed from the recent files.").arg(path));
}

void MainWindow::play() {
    QMetaObject::invokeMethod(
        worker_, [w = worker_] { w->play(); }, Qt::QueuedConnection);
}
void MainWindow::pause() {
    QMetaObject::invokeMethod(
        worker_, [w = worker_] { w->pause(); }, Qt::QueuedConnection);
}
void MainWindow::togglePlay() { playing_ ? pause() : play(); }
void MainWindow::stepOnce() {
    QMetaObject::invokeMethod(
        worker_, [w = worker_] { w->stepOnce(); }, Qt::QueuedConnection);
}
void MainWindow::stepBack() {
    if (processedSteps() > 0) seekTo(processedSteps() - 1);
}
void MainWindow::seekTo(std::size_t steps) {
    seeking_to_ = steps;
    updateStatus();
    QMetaObject::invokeMethod(
        worker_, [w = worker_, steps] { w->seek(steps); }, Qt::QueuedConnection);
}
void MainWindow::runTo(std::size_t steps) {
    QMetaObject::invokeMethod(
        worker_, [w = worker_, steps] { w->runTo(steps); }, Qt::QueuedConnection);
}
void MainWindow::setSpeed(double factor) {
    QMetaObject::invokeMethod(
        worker_, [w = worker_, factor] { w->setSpeed(factor); }, Qt::QueuedConnection);
}

void MainWindow::restartSession() {
    SessionConfig config;
    try {
        config.map = filter_panel_->config(options_.map);
    } catch (const std::exception& e) {
        showError(QString::fromStdString(e.what()));
        return;
    }
    filter_panel_->markApplied();
    if (options_.use_settings) {
        QSettings s;
        s.setValue("filter/name", QString::fromStdString(config.map.filter));
        s.setValue("filter/particles", static_cast<int>(config.map.particles));
        s.setValue("filter/seed", static_cast<qulonglong>(config.map.seed));
    }
    session_ = ++next_session_;
    config.session = session_;
    last_frame_.reset();
    seeking_to_.reset();
    plots_->reset();
    updateThreshold();
    clearInspector();
    QMetaObject::invokeMethod(
        worker_, [w = worker_, config] { w->restart(config); }, Qt::QueuedConnection);
}

void MainWindow::startCompare() {
    if (!cache_) {
        showError(tr("Open a log before starting a comparison."));
        return;
    }
    stopWorker(compare_worker_, compare_thread_);
    if (!compare_view_) {
        compare_view_ = new MapView(this);
        compare_view_->setObjectName("compareView");
        compare_view_->setGrid(map_view_->grid());
        // The panes are zoomed and panned together: a move in either is made in the other.
        connect(map_view_, &MapView::viewMovedByUser, compare_view_,
                [this] { compare_view_->followView(*map_view_); });
        connect(compare_view_, &MapView::viewMovedByUser, map_view_,
                [this] { map_view_->followView(*compare_view_); });
        views_->addWidget(compare_view_);
    }
    compare_worker_ = new SessionWorker(registry_, options_.checkpoint_every);
    connect(compare_worker_, &SessionWorker::frameReady, this, &MainWindow::onCompareFrame);
    connect(compare_worker_, &SessionWorker::error, this, &MainWindow::showError);
    compare_thread_ = startWorker(compare_worker_, this);
    SessionConfig config;
    config.map = filter_panel_->compareConfig(options_.map);
    compare_view_->setCaption(tr("right: %1").arg(QString::fromStdString(config.map.filter)));
    plots_->setCompare(tr("%1 (right)").arg(QString::fromStdString(config.map.filter)));
    map_view_->setCaption(tr("left: %1").arg(filter_panel_->filterName()));
    config.session = ++compare_session_;
    QMetaObject::invokeMethod(
        compare_worker_,
        [w = compare_worker_, c = cache_, config, k = processedSteps()] {
            w->openCache(c, config);
            w->seek(k);
        },
        Qt::QueuedConnection);
}

std::shared_ptr<const map::GridCells> MainWindow::shownMap() const {
    if (!last_frame_ || !last_frame_->snapshot) return nullptr;
    return filter::mapOf(*last_frame_->snapshot);
}

bool MainWindow::exportMapPng(const QString& path) {
    const auto map = shownMap();
    if (!map) {
        showError(tr("There is no map to export yet."));
        return false;
    }
    try {
        exporter::writeMapPng(*map, path.toStdString());
    } catch (const std::exception& e) {
        showError(QString::fromStdString(e.what()));
        return false;
    }
    statusBar()->showMessage(tr("Wrote %1").arg(path), 5000);
    return true;
}

bool MainWindow::exportMapPgmYaml(const QString& pgm_path) {
    const auto map = shownMap();
    if (!map) {
        showError(tr("There is no map to export yet."));
        return false;
    }
    QString yaml = pgm_path;
    if (yaml.endsWith(".pgm")) yaml.chop(4);
    yaml += ".yaml";
    try {
        exporter::writeMapPgmYaml(*map, pgm_path.toStdString(), yaml.toStdString());
    } catch (const std::exception& e) {
        showError(QString::fromStdString(e.what()));
        return false;
    }
    statusBar()->showMessage(tr("Wrote %1 and %2").arg(pgm_path, yaml), 5000);
    return true;
}

bool MainWindow::exportTrajectory(const QString& path) {
    if (!last_frame_ || !last_frame_->snapshot) {
        showError(tr("There is no trajectory to export yet."));
        return false;
    }
    try {
        exporter::writeTrajectory(path.toStdString(), last_frame_->snapshot->best_path);
    } catch (const std::exception& e) {
        showError(QString::fromStdString(e.what()));
        return false;
    }
    statusBar()->showMessage(tr("Wrote %1").arg(path), 5000);
    return true;
}

bool MainWindow::exportScreenshot(const QString& path) {
    if (!views_->grab().save(path, "PNG")) {
        showError(tr("%1: cannot write the screenshot").arg(path));
        return false;
    }
    return true;
}

namespace {
/// The first URL of `mime` that names a local file (not a folder), or an empty string: what a
/// drop opens. Remote URLs, folders and plain text are refused at drag-enter already.
QString droppedFile(const QMimeData* mime) {
    if (!mime || !mime->hasUrls()) return {};
    for (const QUrl& url : mime->urls()) {
        if (url.isLocalFile() && !QFileInfo(url.toLocalFile()).isDir()) return url.toLocalFile();
    }
    return {};
}
}  // namespace

void MainWindow::dragEnterEvent(QDragEnterEvent* event) {
    if (!droppedFile(event->mimeData()).isEmpty()) event->acceptProposedAction();
}

void MainWindow::dropEvent(QDropEvent* event) {
    const QString path = droppedFile(event->mimeData());
    if (path.isEmpty()) return;
    event->acceptProposedAction();
    openLog(path);  // a file that is not a log ends in the error dialog, like File > Open
}

void MainWindow::closeEvent(QCloseEvent* event) {
    if (options_.use_settings) {
        QSettings s;
        s.setValue("window/geometry", saveGeometry());
        s.setValue("window/state", saveState());
        s.setValue("filter/name", filter_panel_->filterName());
        // compareConfig() carries the panel's particles and seed without parsing the form,
        // so a half-typed parameter cannot stop the rest from being saved.
        const run::MapConfig shown = filter_panel_->compareConfig();
        s.setValue("filter/particles", static_cast<int>(shown.particles));
        s.setValue("filter/seed", static_cast<qulonglong>(shown.seed));
        s.setValue("run/speed", speed_->currentData().toDouble());
        s.setValue("recent", recent_);
    }
    QMainWindow::closeEvent(event);
}

}  // namespace rbpf::gui
