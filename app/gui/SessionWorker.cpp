#include "SessionWorker.h"

#include <rbpf/core/Errors.h>
#include <rbpf/io/LogSummary.h>
#include <rbpf/live/LiveConfig.h>
#include <rbpf/live/LiveRun.h>
#include <rbpf/live/LiveSession.h>
#include <rbpf/run/SessionFile.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <utility>

namespace rbpf::gui {

namespace {
constexpr qint64 kFrameIntervalMs = 33;  // ~30 frames per second at most

}  // namespace

SessionWorker::SessionWorker(std::shared_ptr<const plugin::FilterRegistry> registry,
                             std::size_t checkpoint_every)
    : registry_(std::move(registry)),
      checkpoint_every_(std::max<std::size_t>(1, checkpoint_every)) {
    timer_ = new QTimer(this);
    timer_->setSingleShot(true);
    connect(timer_, &QTimer::timeout, this, &SessionWorker::tick);
    clock_.start();
    since_emit_.start();
    renderer_ = std::make_unique<FrameRenderer>([this](FramePtr f) { emit frameReady(f); });
}

SessionWorker::~SessionWorker() = default;

void SessionWorker::beginRun(quint64 id) {
    session_id_ = id;
    emitted_upto_ = 0;  // the next frame carries every step's stats
    checkpoint_count_ = session_->checkpoints();
}

void SessionWorker::fail(const std::exception& e) {
    stopRunning();
    emit error(QString::fromStdString(e.what()));
    // A failing live source (e.g. the recording cannot be written) ends the session.
    if (live_ && !live_finishing_) finishLive(std::string("error: ") + e.what());
}

/// Input warnings found while a log is read ahead are held until the log is shown (logOpened),
/// and sent at once after that.
struct SessionWorker::HeldWarnings {
    bool shown = false;
    std::vector<std::string> held;
};

std::function<void(const std::string&)> SessionWorker::warnInto(
    std::shared_ptr<HeldWarnings> warnings) {
    // The worker outlives every cache it reads.
    return [this, warnings](const std::string& w) {
        if (warnings->shown)
            emit inputWarning(QString::fromStdString(w));
        else
            warnings->held.push_back(w);
    };
}

run::SessionOptions SessionWorker::logOptions() const {
    run::SessionOptions options;
    options.checkpoint_every = checkpoint_every_;
    options.read_ahead = true;
    return options;
}

void SessionWorker::showLog(std::unique_ptr<run::Session> session, quint64 id,
                            HeldWarnings& warnings) {
    stopRunning();
    session_ = std::move(session);
    session_->setSpeed(speed_);
    beginRun(id);
    const io::LogSummary& summary = *session_->summary();
    emit logOpened(QString::fromStdString(session_->input()),
                   QString::fromStdString(io::formatText(summary)),
                   static_cast<quint64>(summary.scans), session_->steps(), id);
    warnings.shown = true;
    for (const auto& w : warnings.held) emit inputWarning(QString::fromStdString(w));
    warnings.held.clear();
    // A log cut short: the Steps before the cut are shown, and the cut is said.
    if (!session_->inputError().empty())
        emit inputWarning(
            QString::fromStdString(session_->inputError() + "; the log ends there: the " +
                                   std::to_string(summary.scans) + " scans before it are shown"));
}

void SessionWorker::openLog(const QString& path, const SessionConfig& config) {
    if (live_) finishLive("another log was opened");
    try {
        run::MapConfig map = config.map;
        auto warnings = std::make_shared<HeldWarnings>();
        map.source.warn = warnInto(warnings);
        showLog(run::Session::openLog(path.toStdString(), map, registry_, logOptions()),
                config.session, *warnings);
        emitFrame(true);
    } catch (const std::exception& e) {
        fail(e);
    }
}

void SessionWorker::openSession(const QString& file, quint64 session) {
    if (live_) finishLive("a session was opened");
    try {
        const std::string path = file.toStdString();
        const run::SessionFile saved = run::readSessionFile(path);
        auto warnings = std::make_shared<HeldWarnings>();
        run::ResumeOptions how;
        how.warn = warnInto(warnings);
        showLog(run::Session::resume(saved, path, registry_, logOptions(), how), session,
                *warnings);
        emit sessionOpened(file, session_->config(), static_cast<quint64>(session_->processed()));
        emitFrame(true);
    } catch (const std::exception& e) {
        fail(e);
    }
}

void SessionWorker::saveSession(const QString& file) {
    if (!session_) {
        emit error(tr("No log is open: there is no session to save."));
        return;
    }
    try {
        session_->save(file.toStdString());
        emit sessionSaved(file, static_cast<quint64>(session_->processed()));
    } catch (const std::exception& e) {
        emit error(
            tr("%1: the session was not saved: %2").arg(file, QString::fromStdString(e.what())));
    }
}

void SessionWorker::openCache(std::shared_ptr<run::StepCache> cache, const SessionConfig& config) {
    stopRunning();
    try {
        run::SessionOptions options;
        options.checkpoint_every = checkpoint_every_;
        session_ = run::Session::overSteps(std::move(cache), config.map, registry_, options);
        session_->setSpeed(speed_);
        beginRun(config.session);
        emitFrame(true);
    } catch (const std::exception& e) {
        session_.reset();
        fail(e);
    }
}

void SessionWorker::restart(const SessionConfig& config) {
    stopRunning();
    if (!session_) return;
    try {
        session_->restart(config.map);
        beginRun(config.session);
        emitFrame(true);
    } catch (const std::exception& e) {
        fail(e);
    }
}

void SessionWorker::emitFrame(bool force) {
    if (!session_) return;
    if (!force &&
        (frame_in_flight_ || renderer_->busy() || since_emit_.elapsed() < kFrameIntervalMs))
        return;
    since_emit_.restart();  // frames 33 ms apart from start to start, whatever a snapshot costs
    const auto& steps = session_->record().steps;
    auto frame = std::make_shared<Frame>();
    frame->snapshot = session_->engine().viewSnapshot();  // no MRPT grid: the renderer draws tiles
    emitted_upto_ = std::min(emitted_upto_, steps.size());
    frame->first_index = emitted_upto_;
    frame->new_stats.assign(steps.begin() + static_cast<std::ptrdiff_t>(emitted_upto_),
                            steps.end());
    emitted_upto_ = steps.size();
    frame->step = session_->lastStep();
    frame->processed = steps.size();
    frame->at_end = session_->atEnd();
    frame->playing = session_->playing();
    frame->memory = session_->engine().memory();
    frame->session = session_id_;
    frame_in_flight_ = true;
    renderer_->submit(std::move(frame));  // the map image is made on the renderer's thread
}

void SessionWorker::stopRunning() {
    timer_->stop();
    const bool was = session_ && session_->playing();
    if (session_) session_->pause();
    if (was) emit playingChanged(false);
}

void SessionWorker::startTimer(double delay_s) {
    timer_->start(static_cast<int>(std::lround(std::max(0.0, delay_s) * 1000.0)));
}

void SessionWorker::play() {
    if (!session_ || session_->atEnd()) return;
    const bool was = session_->playing();
    session_->play();
    if (!was) emit playingChanged(true);
    startTimer(0.0);
}

void SessionWorker::pause() {
    stopRunning();
    emitFrame(true);
}

void SessionWorker::stepOnce() {
    stopRunning();
    if (!session_) return;
    try {
        if (!session_->step() && live_ && !live_finishing_) finishLive("");
    } catch (const std::exception& e) {
        fail(e);
    }
    emitFrame(true);
}

void SessionWorker::runTo(quint64 steps) { seek(steps); }

void SessionWorker::seek(quint64 steps) {
    if (!session_) return;
    const auto k = static_cast<std::size_t>(steps);
    if (k > session_->processed()) {
        // Forward: played (frames flow) until there.
        const bool was = session_->playing();
        session_->play(k);
        if (!session_->playing()) return;
        if (!was) emit playingChanged(true);
        startTimer(0.0);
        return;
    }
    stopRunning();
    try {
        session_->seek(k);
        emitted_upto_ = std::min(emitted_upto_, session_->processed());
        checkpoint_count_ = session_->checkpoints();
    } catch (const std::exception& e) {
        fail(e);
    }
    emitFrame(true);
}

void SessionWorker::setSpeed(double factor) {
    speed_ = factor;
    if (session_ && !live_) session_->setSpeed(factor);
}

void SessionWorker::shutdown() {
    stopRunning();
    if (live_) finishLive("window closed");
    session_.reset();
}

void SessionWorker::tick() {
    if (!session_ || !session_->playing()) return;
    std::optional<double> wait;
    try {
        wait = session_->advance(now());
        checkpoint_count_ = session_->checkpoints();
    } catch (const std::exception& e) {
        fail(e);
        emitFrame(true);
        return;
    }
    if (!wait) {
        emit playingChanged(false);
        if (session_->atEnd() && live_ && !live_finishing_) finishLive("");
        emitFrame(true);
        return;
    }
    emitFrame(false);
    startTimer(*wait);
}

void SessionWorker::openLive(std::shared_ptr<const live::LiveConfig> live, const QString& out_dir,
                             quint64 session) {
    if (live_) finishLive("a new live session was started");
    stopRunning();
    live_cancel_ = false;
    setLiveStopReason("");
    try {
        live::LiveRunOptions options;
        options.interrupted = [this] { return live_cancel_.load(); };
        run::SessionOptions session_options;
        session_options.checkpoint_every = checkpoint_every_;
        auto run =
            live::startLiveRun(*live, out_dir.toStdString(), registry_, session_options, options);
        std::shared_ptr<live::LiveSession> devices =
            static_cast<live::LiveRun*>(run->extension())->liveSession();
        session_ = std::move(run);
        beginRun(session);
        live_dir_ = out_dir;
        live_ = devices;
        emit liveStarted(devices);
        const live::LiveConfig& c = *live;
        const QString summary =
            tr("Live session: %1\nkobuki: %2\nlidar: %3 %4\nfilter: %5, %6 particles, seed %7\n"
               "recording: %8")
                .arg(c.simulated ? tr("simulated robot (world %1)")
                                       .arg(QString::fromStdString(c.simulation.world))
                                 : tr("hardware"))
                .arg(QString::fromStdString(c.kobuki.port))
                .arg(QString::fromStdString(c.lidar.driver))
                .arg(QString::fromStdString(c.lidar.port))
                .arg(QString::fromStdString(c.map.filter))
                .arg(c.map.particles)
                .arg(c.map.seed)
                .arg(QString::fromStdString(session_->input()));
        emit logOpened(QString::fromStdString(session_->input()), summary, 0, session_->steps(),
                       session);
        // Steps come at the sensor's pace: process each as soon as it arrives.
        session_->setSpeed(0.0);
        emitFrame(true);
        play();
    } catch (const std::exception& e) {
        live_.reset();
        fail(e);
    }
}

void SessionWorker::endLive() {
    if (live_) finishLive("");
}

void SessionWorker::setLiveStopReason(const std::string& reason) {
    std::lock_guard<std::mutex> lock(live_reason_mutex_);
    live_reason_ = reason;
}

void SessionWorker::finishLive(std::string reason) {
    if (live_finishing_ || !session_) return;
    live_finishing_ = true;
    stopRunning();
    {
        // The GUI said why (stop action, window closed); else the caller's reason.
        std::lock_guard<std::mutex> lock(live_reason_mutex_);
        if (!live_reason_.empty()) reason = live_reason_;
        live_reason_.clear();
    }
    const QString dir = live_dir_;
    auto* run = static_cast<live::LiveRun*>(session_->extension());
    try {
        // Everything received is still mapped: the source ends after the last queued Step.
        session_->requestStop(reason);
        session_->finish(dir.toStdString());
        live_.reset();
        const live::LiveFigures& f = run->figures();
        const auto ss = run->live().sourceStats();
        emit liveFinished(dir, tr("Live session %1: %2 scans received, %3 recorded, %4 mapped; "
                                  "real-time factor %5 (seconds of data mapped per second of "
                                  "filter time: above 1 the filter keeps up with the sensor); "
                                  "latency p95 %6 ms (scan to map). Saved in %7")
                                   .arg(QString::fromStdString(session_->stopReason()))
                                   .arg(ss.scans_received)
                                   .arg(ss.steps_recorded)
                                   .arg(f.steps)
                                   .arg(f.real_time_factor, 0, 'f', 1)
                                   .arg(f.latency_p95_ms, 0, 'f', 1)
                                   .arg(dir));
    } catch (const std::exception& e) {
        live_.reset();
        run->live().shutdown();
        emit liveFinished(dir, tr("Live session %1: %2 (the recording %3/live.rawlog is kept)")
                                   .arg(QString::fromStdString(session_->stopReason()))
                                   .arg(QString::fromStdString(e.what()))
                                   .arg(dir));
        emit error(QString::fromStdString(e.what()));
    }
    live_finishing_ = false;
    emitFrame(true);
}

}  // namespace rbpf::gui
