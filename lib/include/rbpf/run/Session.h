#pragma once
// One mapping run, the same for every front end (`rbpf map`, `rbpf live`, rbpf-studio's
// worker): it owns the Source, the Engine and the Runner between them; takes checkpoints so it
// can seek back and replay; paces playback (real time x speed, pause, step, run to a step);
// keeps why the run stops; and finish() writes the output folder. Qt-free. Not thread-safe,
// except requestStop(): the thread that drives it owns it.

#include <rbpf/core/Params.h>
#include <rbpf/filter/Engine.h>
#include <rbpf/run/MapConfig.h>
#include <rbpf/run/PlaybackClock.h>
#include <rbpf/run/Runner.h>

#include <chrono>
#include <cstddef>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>

namespace rbpf::io {
struct LogSummary;
}
namespace rbpf::plugin {
class FilterRegistry;
}

namespace rbpf::run {

class CachedSource;
class Session;
class StepCache;
struct SessionFile;

/// What a front end adds to a run whose Source is a device (live::LiveRun): how to end the
/// source, and the files it writes beside the map.
class SessionExtension {
   public:
    virtual ~SessionExtension() = default;
    /// The run was asked to stop: the source should end after the Steps it holds.
    virtual void stopSource() = 0;
    /// Why the source ended or is ending on its own (say "tour complete"), or empty.
    virtual std::string stopReason() const { return {}; }
    /// After each Step processed for the first time (not replays after a seek).
    virtual void onStep(const RunRecord& /*record*/, const filter::StepStats& /*stats*/) {}
    /// Called by Session::finish() once the source has ended, before anything is written.
    virtual void sourceEnded() {}
    /// After the map files and report.json are written into `dir`: the extension's own files.
    virtual void finish(const std::string& dir, const Session& session) = 0;
};

struct SessionOptions {
    /// Keep every Step read and a checkpoint every this many Steps (and at step 0), so the run
    /// can seek back and restart (rbpf-studio); 0: neither, memory stays flat (`rbpf map`,
    /// `rbpf live`).
    std::size_t checkpoint_every = 0;
    /// Read the whole log when it is opened (rbpf-studio: its summary and length are known at
    /// once; the log is read once for both). Needs checkpoint_every > 0.
    bool read_ahead = false;
};

/// How a saved run is resumed (Session::resume).
struct ResumeOptions {
    /// The log to read, when it is no longer where the run was saved from; empty: that one.
    std::string log;
    /// Input warnings of the log (io::SourceOptions::warn).
    std::function<void(const std::string&)> warn;
};

class Session {
   public:
    /// Opens a log as `rbpf map` does (config.source; IoError naming the file) and creates the
    /// engine of config.filter (ConfigError for an unknown filter or a bad parameter).
    static std::unique_ptr<Session> openLog(const std::string& path, const MapConfig& config,
                                            std::shared_ptr<const plugin::FilterRegistry> registry,
                                            const SessionOptions& options = {});
    /// A run saved with save(), going on where it stopped: its log is opened as openLog does
    /// (with the saved configuration), the Steps the run had processed are read again without
    /// processing them, and the filter's state is restored; from there every step is what the
    /// uninterrupted run's would have been. `file` names the session in messages. ConfigError
    /// for a filter this rbpf does not have; IoError when the log cannot be opened or is not
    /// the one the run was saved from, or the state is corrupt.
    static std::unique_ptr<Session> resume(const SessionFile& saved, const std::string& file,
                                           std::shared_ptr<const plugin::FilterRegistry> registry,
                                           const SessionOptions& options,
                                           const ResumeOptions& how = {});
    /// A run over the Steps another Session read (a comparison: two filters, one reading).
    /// Needs options.checkpoint_every > 0.
    static std::unique_ptr<Session> overSteps(
        std::shared_ptr<StepCache> steps, const MapConfig& config,
        std::shared_ptr<const plugin::FilterRegistry> registry, const SessionOptions& options);
    /// A run over any Source, named `input` in report.json (a live one: the recording), with
    /// the extension that can end it.
    Session(std::unique_ptr<io::Source> source, std::string input, const MapConfig& config,
            std::shared_ptr<const plugin::FilterRegistry> registry, const SessionOptions& options,
            std::unique_ptr<SessionExtension> extension = {});
    ~Session();
    Session(const Session&) = delete;
    Session& operator=(const Session&) = delete;

    const MapConfig& config() const { return config_; }
    /// The filter's parameters, resolved from the config against the filter's specs.
    const ParamSet& params() const { return params_; }
    const std::string& input() const { return input_; }
    /// The log's summary, when opened with read_ahead (nullptr otherwise).
    const io::LogSummary* summary() const { return summary_.get(); }
    /// The Steps read so far, to share with another Session (nullptr without checkpoints).
    const std::shared_ptr<StepCache>& steps() const { return cache_; }
    SessionExtension* extension() const { return extension_.get(); }

    // --- the run ---
    /// Processes the next Step (nullopt at the end of the source, or once a stop was requested
    /// of a source without an extension). Throws what the source and engine throw.
    std::optional<filter::StepStats> step();
    std::size_t processed() const { return runner_->record().steps.size(); }
    bool atEnd() const { return at_end_; }
    const RunRecord& record() const { return runner_->record(); }
    const filter::Engine& engine() const { return runner_->engine(); }
    const std::shared_ptr<const io::Step>& lastStep() const { return runner_->lastStep(); }
    std::size_t checkpoints() const { return checkpoints_.size(); }
    /// Source progress in [0, 1]; negative when unknown (live).
    double progress() const { return runner_->source().progress(); }
    /// Goes back to `steps` processed Steps (restores the nearest checkpoint before it and
    /// replays); forward, plays until there (see advance()). Needs checkpoints.
    void seek(std::size_t steps);
    /// A new engine with `config` (filter, particles, seed, params) from step 0 of the same
    /// Steps. Needs checkpoints.
    void restart(const MapConfig& config);

    // --- saving ---
    /// Why save() would refuse (empty: it would not): a filter that cannot write its state
    /// (mrpt-rbpf), or a live run (kept as its recording).
    std::string whyNotSavable() const;
    bool canSave() const { return whyNotSavable().empty(); }
    /// Writes the run as it stands to the session file `path` (run/SessionFile.h). RuntimeError
    /// with whyNotSavable() when it cannot; IoError naming the file that cannot be written.
    void save(const std::string& path) const;
    /// The session file this run was resumed from (empty: it started at the log's first scan)
    /// and the steps it held.
    const std::string& resumedFrom() const { return resumed_from_; }
    std::size_t resumedAt() const { return resumed_at_; }

    // --- pacing ---
    /// Real-time factor (> 0), or <= 0 for as fast as possible (the default).
    void setSpeed(double factor);
    double speed() const { return speed_; }
    /// Plays from here; pauses once `until` Steps are processed (0: at the end).
    void play(std::size_t until = 0);
    void pause() { playing_ = false; }
    bool playing() const { return playing_; }
    /// While playing, at wall time `now_s` (seconds of any steady clock): processes the next
    /// Step and returns the seconds to wait before calling again (0: at once). Returns nullopt,
    /// and pauses, when the target is reached or the source ended (or when not playing).
    std::optional<double> advance(double now_s);

    // --- the end ---
    /// Asks the run to end (thread-safe). The first non-empty reason is kept; a device source
    /// delivers what it holds first.
    void requestStop(const std::string& reason = {});
    bool stopRequested() const;
    /// The error that ended a log early (cut short, a corrupt record), with its file and line;
    /// empty when the log was read to its end. The Steps before it are mapped (not with
    /// config.source.limits.strict: then the error is thrown as before).
    const std::string& inputError() const { return input_error_; }
    /// Why the run ended: the requested reason, else the extension's, else "input ended early:
    /// <inputError()>", else "source ended".
    std::string stopReason() const;
    /// Seconds since the session was created.
    double elapsedSeconds() const;
    /// Ends the run and writes `dir` (created if missing): a source with an extension is asked
    /// to stop and what it still delivers is processed; then the map files (writeMapOutputs),
    /// report.json and the extension's files. IoError "<input>: no laser scans to map" when no
    /// Step was processed, or naming the file that cannot be written.
    void finish(const std::string& dir);
    /// finish() for a run that ends with it (rbpf map): the filter is released as soon as its
    /// final state is taken, before the map files are written, so that writing them does not
    /// add to the memory every particle's map holds. Afterwards only processed(), stopReason(),
    /// inputError() and elapsedSeconds() may be called.
    void finishAndRelease(const std::string& dir);

   private:
    void finish(const std::string& dir, bool release_filter);
    /// What every constructor does first: the configuration, its parameters resolved.
    Session(std::string input, const MapConfig& config,
            std::shared_ptr<const plugin::FilterRegistry> registry, const SessionOptions& options,
            std::unique_ptr<SessionExtension> extension);
    Session(std::shared_ptr<StepCache> cache, std::string input, const MapConfig& config,
            std::shared_ptr<const plugin::FilterRegistry> registry, const SessionOptions& options);
    void createRunner(std::unique_ptr<io::Source> source);
    void restore(const SessionFile& saved, const std::string& file);
    void createRunnerOverCache();
    void checkpoint();

    MapConfig config_;
    ParamSet params_;
    std::string input_;
    std::shared_ptr<const plugin::FilterRegistry> registry_;
    SessionOptions options_;
    std::unique_ptr<SessionExtension> extension_;
    std::shared_ptr<StepCache> cache_;
    std::unique_ptr<io::LogSummary> summary_;
    std::unique_ptr<Runner> runner_;
    CachedSource* cursor_ = nullptr;  ///< owned by runner_ (with checkpoints)
    std::map<std::size_t, std::shared_ptr<const filter::EngineState>> checkpoints_;
    std::size_t first_runs_ = 0;  ///< Steps processed for the first time (not replays)
    std::string input_error_;
    bool at_end_ = false;
    std::string resumed_from_;
    std::size_t resumed_at_ = 0;

    bool playing_ = false;
    std::size_t target_ = 0;
    double speed_ = 0.0;
    bool pacing_started_ = false;
    PlaybackClock pacing_;

    mutable std::mutex stop_mutex_;
    bool stop_requested_ = false;  ///< under stop_mutex_
    std::string stop_reason_;      ///< under stop_mutex_
    std::chrono::steady_clock::time_point created_;
};

}  // namespace rbpf::run
