#pragma once

// The worker that owns a Runner (Source -> Engine) and lives in its own QThread. It plays,
// pauses, steps, runs to a step and seeks back by restoring the nearest checkpoint and
// replaying cached Steps. Every slot is meant to be invoked queued from the GUI thread;
// results come back as signals (frames throttled to ~30 per second).

#include "Frame.h"
#include "FrameRenderer.h"
#include "StepCache.h"

#include <rbpf/filter/Engine.h>
#include <rbpf/plugin/FilterRegistry.h>
#include <rbpf/run/MapConfig.h>
#include <rbpf/run/PlaybackClock.h>
#include <rbpf/run/Runner.h>

#include <QElapsedTimer>
#include <QObject>
#include <QString>
#include <QTimer>

#include <atomic>
#include <cstddef>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

namespace rbpf::live {
struct LiveConfig;
class LiveSession;
class LiveTimings;
}  // namespace rbpf::live

namespace rbpf::gui {

/// Which filter a session runs, and how.
struct SessionConfig {
    std::string filter = run::kDefaultFilter;
    filter::EngineConfig engine;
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
    /// Summarises and opens `path`, then creates the engine. Errors: error() signal.
    void openLog(const QString& path, const rbpf::gui::SessionConfig& config);
    /// Opens an already-read log again: shares `cache` (used by the compare session).
    void openCache(std::shared_ptr<rbpf::gui::StepCache> cache,
                   const rbpf::gui::SessionConfig& config);
    /// Starts a live session (LiveSession: this thread waits while the devices connect; see
    /// cancelLive()), records into `out_dir`/live.rawlog and plays Steps as they arrive. When
    /// the session ends (LiveSession::requestStop(), the simulated tour done, a recording
    /// error, shutdown or another log opened) the rest is processed and the output folder is
    /// written (live::writeLiveOutputs), then liveFinished().
    void openLive(std::shared_ptr<const rbpf::live::LiveConfig> live, const QString& out_dir,
                  const rbpf::gui::SessionConfig& config);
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
                   std::shared_ptr<rbpf::gui::StepCache> cache, quint64 session);
    void frameReady(const rbpf::gui::FramePtr& frame);
    void playingChanged(bool playing);
    void error(const QString& message);
    /// An input warning of the log being read ("file:line: ..."), from whichever thread reads it.
    void inputWarning(const QString& message);
    void liveStarted(std::shared_ptr<rbpf::live::LiveSession> session);
    /// `dir` is the output folder; `message` the session's headline figures (or what failed).
    void liveFinished(const QString& dir, const QString& message);

   private:
    void tick();
    bool processOne();
    void createRunner();
    void emitFrame(bool force);
    void stopRunning();
    void startPacing();
    void fail(const std::exception& e);
    void finishLive(std::string reason);

    std::shared_ptr<const plugin::FilterRegistry> registry_;
    std::size_t checkpoint_every_;
    SessionConfig config_;
    std::shared_ptr<StepCache> cache_;
    std::unique_ptr<run::Runner> runner_;
    CachedSource* source_ = nullptr;  ///< owned by runner_
    std::map<std::size_t, std::shared_ptr<const filter::EngineState>> checkpoints_;
    std::atomic<std::size_t> checkpoint_count_{0};
    std::vector<filter::StepStats> stats_;
    std::size_t emitted_upto_ = 0;
    std::shared_ptr<const io::Step> last_step_;
    bool running_ = false;
    bool at_end_ = false;
    std::size_t target_ = 0;  ///< 0: play to the end
    double speed_ = 0.0;
    QTimer* timer_ = nullptr;
    QElapsedTimer since_emit_;
    QElapsedTimer play_clock_;
    run::PlaybackClock pacing_;  ///< real-time pacing, on play_clock_'s seconds
    std::atomic<bool> frame_in_flight_{false};

    // Live session (empty otherwise).
    std::shared_ptr<live::LiveSession> live_;
    std::shared_ptr<const live::LiveConfig> live_config_;
    QString live_dir_;
    std::unique_ptr<live::LiveTimings> live_timings_;
    std::size_t live_timed_ = 0;  ///< Steps timed so far (replays after a seek are not)
    QElapsedTimer live_clock_;
    std::atomic<bool> live_cancel_{false};
    bool live_finishing_ = false;
    std::mutex live_reason_mutex_;
    std::string live_reason_;                  ///< under live_reason_mutex_
    std::unique_ptr<FrameRenderer> renderer_;  ///< last member: its thread stops first
};

}  // namespace rbpf::gui

Q_DECLARE_METATYPE(rbpf::gui::SessionConfig)
Q_DECLARE_METATYPE(std::shared_ptr<rbpf::gui::StepCache>)
Q_DECLARE_METATYPE(std::shared_ptr<rbpf::live::LiveSession>)
