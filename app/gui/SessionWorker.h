#pragma once

// The worker that owns a run::Session and lives in its own QThread: the Session plays,
// pauses, steps, runs to a step, seeks back and ends live runs; the worker times its calls
// with a QTimer and sends frames. Every slot is meant to be invoked queued from the GUI thread;
// results come back as signals (frames throttled to ~30 per second).

#include "Frame.h"
#include "FrameRenderer.h"

#include <rbpf/plugin/FilterRegistry.h>
#include <rbpf/run/MapConfig.h>
#include <rbpf/run/Session.h>
#include <rbpf/run/StepCache.h>

#include <QElapsedTimer>
#include <QObject>
#include <QString>
#include <QTimer>

#include <atomic>
#include <cstddef>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

namespace rbpf::live {
struct LiveConfig;
class LiveSession;
}  // namespace rbpf::live

namespace rbpf::gui {

/// What a session runs: the configuration `rbpf map` would run (filter, particles, seed and
/// parameters from the filter panel; source and output options as rbpf-studio --config gave).
struct SessionConfig {
    run::MapConfig map;
    /// Copied into every Frame of the run, so the GUI can drop frames of a run it replaced.
    quint64 session = 0;
};

class SessionWorker : public QObject {
    Q_OBJECT
   public:
    /// Checkpoints are taken every `checkpoint_every` processed Steps (and at step 0).
    SessionWorker(std::shared_ptr<const plugin::FilterRegistry> registry,
                  std::size_t checkpoint_every = 50);
    ~SessionWorker() override;

    /// The GUI calls this (from its thread) once it has drawn a frame; until then no
    /// throttled frame is sent, so a slow GUI never builds a queue.
    void acknowledgeFrame() { frame_in_flight_ = false; }
    std::size_t checkpointCount() const { return checkpoint_count_; }
    /// Aborts openLive() while it waits for the devices (thread-safe).
    void cancelLive() { live_cancel_ = true; }
    /// Why the live session ends, for live.json (thread-safe; call before requestStop()).
    void setLiveStopReason(const std::string& reason);

   public slots:
    /// Reads `path` (once, for its Steps and its summary) as `rbpf map` does, then creates the
    /// engine. Errors: error() signal.
    void openLog(const QString& path, const rbpf::gui::SessionConfig& config);
    /// Opens a session file (File > Open session): its log is read as openLog() reads one and
    /// the run goes on from the step it holds (run::Session::resume), then sessionOpened().
    /// Errors: error() signal; what was shown stays.
    void openSession(const QString& file, quint64 session);
    /// Writes the run as it stands to a session file (run::Session::save), then sessionSaved();
    /// a filter that cannot save, a live run or a file that cannot be written: error().
    void saveSession(const QString& file);
    /// Opens an already-read log again: shares `cache` (used by the compare session).
    void openCache(std::shared_ptr<rbpf::run::StepCache> cache,
                   const rbpf::gui::SessionConfig& config);
    /// Starts a live run (live::startLiveRun: this thread waits while the devices connect; see
    /// cancelLive()), recording into `out_dir`/live.rawlog, and plays Steps as they arrive. When
    /// the session ends (LiveSession::requestStop(), the simulated tour done, its duration, a
    /// recording error, shutdown or another log opened) the rest is processed and the output
    /// folder is written (run::Session::finish), then liveFinished(). The filter is the live
    /// config's (`config.map`, as `rbpf live` runs it).
    void openLive(std::shared_ptr<const rbpf::live::LiveConfig> live, const QString& out_dir,
                  quint64 session);
    /// Ends the live session now, playing or paused (what was received is mapped first).
    void endLive();
    /// A new engine with `config`, from step 0 of the same log.
    void restart(const rbpf::gui::SessionConfig& config);
    void play();
    void pause();
    void stepOnce();
    /// Plays until `steps` Steps are processed (or the log ends), then pauses.
    void runTo(quint64 steps);
    /// Goes to `steps` processed Steps: back through the nearest checkpoint, or forward.
    void seek(quint64 steps);
    /// Real-time factor (0.1 .. 10); <= 0 means as fast as possible.
    void setSpeed(double factor);
    void shutdown();

   signals:
    /// `session`: the id of the run that starts on it (SessionConfig::session).
    void logOpened(const QString& path, const QString& summary, quint64 scans,
                   std::shared_ptr<rbpf::run::StepCache> cache, quint64 session);
    void frameReady(const rbpf::gui::FramePtr& frame);
    /// A session file was opened: its run's configuration (for the filter panel) and the steps
    /// it holds. Comes after logOpened().
    void sessionOpened(const QString& file, const rbpf::run::MapConfig& config, quint64 steps);
    void sessionSaved(const QString& file, quint64 steps);
    void playingChanged(bool playing);
    void error(const QString& message);
    /// An input warning of the log being read ("file:line: ..."), from whichever thread reads it.
    void inputWarning(const QString& message);
    void liveStarted(std::shared_ptr<rbpf::live::LiveSession> session);
    /// `dir` is the output folder; `message` the session's headline figures (or what failed).
    void liveFinished(const QString& dir, const QString& message);

   private:
    struct HeldWarnings;
    std::function<void(const std::string&)> warnInto(std::shared_ptr<HeldWarnings> warnings);
    run::SessionOptions logOptions() const;
    /// Makes `session` (a log read ahead) the run shown, with frames tagged `id`: logOpened(),
    /// then the warnings held while it was read.
    void showLog(std::unique_ptr<run::Session> session, quint64 id, HeldWarnings& warnings);
    void tick();
    /// session_ is a new run (or restarted) with frames tagged `id`.
    void beginRun(quint64 id);
    void emitFrame(bool force);
    void stopRunning();
    void startTimer(double delay_s);
    void fail(const std::exception& e);
    void finishLive(std::string reason);
    double now() const { return static_cast<double>(clock_.nsecsElapsed()) * 1e-9; }

    std::shared_ptr<const plugin::FilterRegistry> registry_;
    std::size_t checkpoint_every_;
    quint64 session_id_ = 0;
    std::unique_ptr<run::Session> session_;
    std::atomic<std::size_t> checkpoint_count_{0};
    double speed_ = 0.0;            ///< the speed every log plays at (live: as fast as Steps come)
    std::size_t emitted_upto_ = 0;  ///< Steps whose stats a frame has carried
    QTimer* timer_ = nullptr;
    QElapsedTimer clock_;
    QElapsedTimer since_emit_;
    std::atomic<bool> frame_in_flight_{false};

    // Live session (empty otherwise).
    std::shared_ptr<live::LiveSession> live_;
    QString live_dir_;
    std::atomic<bool> live_cancel_{false};
    bool live_finishing_ = false;
    std::mutex live_reason_mutex_;
    std::string live_reason_;                  ///< under live_reason_mutex_
    std::unique_ptr<FrameRenderer> renderer_;  ///< last member: its thread stops first
};

}  // namespace rbpf::gui

Q_DECLARE_METATYPE(rbpf::gui::SessionConfig)
Q_DECLARE_METATYPE(rbpf::run::MapConfig)
Q_DECLARE_METATYPE(std::shared_ptr<rbpf::run::StepCache>)
Q_DECLARE_METATYPE(std::shared_ptr<rbpf::live::LiveSession>)
