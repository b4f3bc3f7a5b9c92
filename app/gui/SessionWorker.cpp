#include "SessionWorker.h"

#include <rbpf/core/Errors.h>
#include <rbpf/io/LogFormat.h>
#include <rbpf/io/LogSummary.h>
#include <rbpf/live/LiveConfig.h>
#include <rbpf/live/LiveOutputs.h>
#include <rbpf/live/LiveSession.h>
#include <rbpf/live/SimulatedRobot.h>

#include <algorithm>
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
    since_emit_.start();
    renderer_ = std::make_unique<FrameRenderer>([this](FramePtr f) { emit frameReady(f); });
}

SessionWorker::~SessionWorker() = default;

void SessionWorker::fail(const std::exception& e) {
    stopRunning();
    emit error(QString::fromStdString(e.what()));
    // A failing live source (e.g. the recording cannot be written) ends the session.
    if (live_ && !live_finishing_) finishLive(std::string("error: ") + e.what());
}

void SessionWorker::openLog(const QString& path, const SessionConfig& config) {
    if (live_) finishLive("another log was opened");
    try {
        const std::string p = path.toStdString();
        // As `rbpf info` opens it: a file of no known format is refused by io::openSource. Its
        // input warnings go to the window (the worker outlives every cache it reads).
        io::SourceOptions options;
        options.warn = [this](const std::string& w) {
            emit inputWarning(QString::fromStdString(w));
        };
        auto source = io::openSource(p, options);
        const io::LogSummary summary = io::summarizeLog(p);
        auto cache = std::make_shared<StepCache>(std::move(source));
        emit logOpened(path, QString::fromStdString(io::formatText(summary)),
                       static_cast<quint64>(summary.scans), cache, config.session);
        openCache(cache, config);
    } catch (const std::exception& e) {
        fail(e);
    }
}

void SessionWorker::openCache(std::shared_ptr<StepCache> cache, const SessionConfig& config) {
    stopRunning();
    cache_ = std::move(cache);
    restart(config);
}

void SessionWorker::restart(const SessionConfig& config) {
    stopRunning();
    if (!cache_) return;
    try {
        config_ = config;
        checkpoints_.clear();
        createRunner();
        emitFrame(true);
    } catch (const std::exception& e) {
        runner_.reset();
        source_ = nullptr;
        fail(e);
    }
}

void SessionWorker::createRunner() {
    filter::EnginePtr engine = registry_->create(config_.filter, config_.engine);
    auto source = std::make_unique<CachedSource>(cache_);
    source_ = source.get();
    runner_ = std::make_unique<run::Runner>(std::move(source), std::move(engine));
    stats_.clear();
    emitted_upto_ = 0;
    last_step_.reset();
    at_end_ = false;
    if (auto state = runner_->engine().saveState()) checkpoints_[0] = std::move(state);
    checkpoint_count_ = checkpoints_.size();
}

bool SessionWorker::processOne() {
    if (!runner_ || at_end_) return false;
    const std::size_t index = source_->cursor();
    std::optional<filter::StepStats> stats = runner_->step();
    if (!stats) {
        at_end_ = true;
        if (live_ && !live_finishing_) finishLive(live_->tourFinished() ? "tour complete" : "");
        return false;
    }
    stats_.push_back(*stats);
    if (live_ && stats_.size() > live_timed_) {  // a new Step, not a replay after a seek
        live_timings_->onStep(runner_->record(), *stats);
        live_timed_ = stats_.size();
        if (live_->tourFinished()) live_->requestStop();
    }
    if (std::optional<io::Step> s = cache_->at(index)) {
        last_step_ = std::make_shared<const io::Step>(std::move(*s));
    }
    const std::size_t n = stats_.size();
    if (n % checkpoint_every_ == 0 && checkpoints_.count(n) == 0) {
        if (auto state = runner_->engine().saveState()) checkpoints_[n] = std::move(state);
        checkpoint_count_ = checkpoints_.size();
    }
    return true;
}

void SessionWorker::emitFrame(bool force) {
    if (!runner_) return;
    if (!force &&
        (frame_in_flight_ || renderer_->busy() || since_emit_.elapsed() < kFrameIntervalMs))
        return;
    since_emit_.restart();  // frames 33 ms apart from start to start, whatever a snapshot costs
    auto frame = std::make_shared<Frame>();
    frame->snapshot = runner_->engine().snapshot();
    emitted_upto_ = std::min(emitted_upto_, stats_.size());
    frame->first_index = emitted_upto_;
    frame->new_stats.assign(stats_.begin() + static_cast<std::ptrdiff_t>(emitted_upto_),
                            stats_.end());
    emitted_upto_ = stats_.size();
    frame->step = last_step_;
    frame->processed = stats_.size();
    frame->at_end = at_end_;
    frame->playing = running_;
    frame->memory = runner_->engine().memory();
    frame->session = config_.session;
    frame_in_flight_ = true;
    renderer_->submit(std::move(frame));  // the map image is made on the renderer's thread
}

void SessionWorker::stopRunning() {
    timer_->stop();
    if (running_) {
        running_ = false;
        emit playingChanged(false);
    }
}

void SessionWorker::play() {
    if (!runner_ || at_end_) return;
    target_ = 0;
    if (!running_) {
        running_ = true;
        emit playingChanged(true);
    }
    startPacing();
    timer_->start(0);
}

void SessionWorker::startPacing() {
    play_clock_.start();
    if (speed_ > 0.0) pacing_.start(last_step_ ? last_step_->timestamp : 0.0, 0.0, speed_);
}

void SessionWorker::pause() {
    stopRunning();
    emitFrame(true);
}

void SessionWorker::stepOnce() {
    stopRunning();
    try {
        processOne();
    } catch (const std::exception& e) {
        fail(e);
    }
    emitFrame(true);
}

void SessionWorker::runTo(quint64 steps) {
    if (!runner_) return;
    if (steps <= stats_.size()) {
        seek(steps);
        return;
    }
    play();
    target_ = static_cast<std::size_t>(steps);
}

void SessionWorker::seek(quint64 steps) {
    if (!runner_) return;
    const auto k = static_cast<std::size_t>(steps);
    if (k > stats_.size()) {
        runTo(steps);
        return;
    }
    stopRunning();
    try {
        auto it = checkpoints_.upper_bound(k);
        if (it != checkpoints_.begin()) {
            --it;
            runner_->engine().restoreState(*it->second);
            runner_->rewindRecord(it->first);
            source_->rewind(it->first);
            stats_.resize(it->first);
            at_end_ = false;
        } else {
            // This engine cannot save states: the only way back is a new engine from step 0.
            createRunner();
        }
        last_step_.reset();
        if (!stats_.empty()) {
            if (auto s = cache_->at(stats_.size() - 1))
                last_step_ = std::make_shared<const io::Step>(std::move(*s));
        }
        while (stats_.size() < k && processOne()) {
        }
    } catch (const std::exception& e) {
        fail(e);
    }
    emitFrame(true);
}

void SessionWorker::setSpeed(double factor) {
    speed_ = factor;
    if (running_) startPacing();
}

void SessionWorker::shutdown() {
    stopRunning();
    if (live_) finishLive("window closed");
    runner_.reset();
    source_ = nullptr;
    cache_.reset();
    checkpoints_.clear();
}

void SessionWorker::tick() {
    if (!running_) return;
    bool more = false;
    try {
        more = processOne();
    } catch (const std::exception& e) {
        fail(e);
        emitFrame(true);
        return;
    }
    const bool reached = target_ > 0 && stats_.size() >= target_;
    if (!more || reached) {
        stopRunning();
        emitFrame(true);
        return;
    }
    emitFrame(false);
    int delay_ms = 0;
    if (speed_ > 0.0 && last_step_)
        delay_ms =
            static_cast<int>(pacing_.wait(last_step_->timestamp,
                                          static_cast<double>(play_clock_.elapsed()) / 1000.0) *
                             1000.0);
    timer_->start(delay_ms);
}

void SessionWorker::openLive(std::shared_ptr<const live::LiveConfig> live, const QString& out_dir,
                             const SessionConfig& config) {
    if (live_) finishLive("a new live session was started");
    stopRunning();
    live_cancel_ = false;
    setLiveStopReason("");
    try {
        std::filesystem::create_directories(out_dir.toStdString());
        const std::string rawlog =
            (std::filesystem::path(out_dir.toStdString()) / "live.rawlog").string();
        auto session =
            live::LiveSession::start(*live, rawlog, [this] { return live_cancel_.load(); });
        live_config_ = std::move(live);
        live_dir_ = out_dir;
        live_timings_ = std::make_unique<live::LiveTimings>();
        live_timed_ = 0;
        live_clock_.start();
        live_ = session;
        emit liveStarted(session);
        auto cache = std::make_shared<StepCache>(session->stepSource());
        const live::LiveConfig& c = session->config();
        const QString summary =
            tr("Live session: %1\nkobuki: %2\nlidar: %3 %4\nrecording: %5")
                .arg(c.simulated ? tr("simulated robot (world %1)")
                                       .arg(QString::fromStdString(c.simulation.world))
                                 : tr("hardware"))
                .arg(QString::fromStdString(c.kobuki.port))
                .arg(QString::fromStdString(c.lidar.driver))
                .arg(QString::fromStdString(c.lidar.port))
                .arg(QString::fromStdString(rawlog));
        emit logOpened(QString::fromStdString(rawlog), summary, 0, cache, config.session);
        speed_ = 0.0;  // Steps come at the sensor's pace: process each as soon as it arrives
        openCache(cache, config);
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
    if (live_finishing_) return;
    live_finishing_ = true;
    {
        // The GUI said why (stop action, window closed); else the caller's reason.
        std::lock_guard<std::mutex> lock(live_reason_mutex_);
        if (!live_reason_.empty()) reason = live_reason_;
        live_reason_.clear();
    }
    if (reason.empty()) reason = "source ended";
    const std::shared_ptr<live::LiveSession> session = live_;
    const QString dir = live_dir_;
    try {
        session->requestStop();
        // Everything received is still mapped: the source ends after the last queued Step.
        while (runner_ && !at_end_ && processOne()) {
        }
        live_.reset();
        session->shutdown();
        if (!runner_) throw IoError("live: the session ended before the filter started");
        const auto final_state = runner_->engine().snapshot();
        live::LiveRunResult result;
        result.record = &runner_->record();
        result.final_state = final_state.get();
        result.memory = runner_->engine().memory();
        live::LiveConfig c = *live_config_;
        c.map.filter = config_.filter;
        c.map.particles = config_.engine.particles;
        c.map.seed = config_.engine.seed;
        result.config = &c.map;
        result.params = &config_.engine.params;
        result.timings = live_timings_.get();
        result.stop_reason = reason;
        result.session_seconds = static_cast<double>(live_clock_.elapsed()) / 1000.0;
        const live::LiveFigures f = live::writeLiveOutputs(dir.toStdString(), *session, result);
        const auto ss = session->sourceStats();
        emit liveFinished(dir, tr("Live session %1: %2 scans received, %3 recorded, %4 mapped; "
                                  "real-time factor %5; latency p95 %6 ms. Saved in %7")
                                   .arg(QString::fromStdString(reason))
                                   .arg(ss.scans_received)
                                   .arg(ss.steps_recorded)
                                   .arg(f.steps)
                                   .arg(f.real_time_factor, 0, 'f', 1)
                                   .arg(f.latency_p95_ms, 0, 'f', 1)
                                   .arg(dir));
    } catch (const std::exception& e) {
        live_.reset();
        session->shutdown();
        emit liveFinished(dir, tr("Live session %1: %2 (the recording %3/live.rawlog is kept)")
                                   .arg(QString::fromStdString(reason))
                                   .arg(QString::fromStdString(e.what()))
                                   .arg(dir));
        emit error(QString::fromStdString(e.what()));
    }
    live_finishing_ = false;
    emitFrame(true);
}

}  // namespace rbpf::gui
