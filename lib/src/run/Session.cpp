#include <rbpf/run/Session.h>

#include <rbpf/core/BinaryStream.h>
#include <rbpf/core/Errors.h>
#include <rbpf/io/LogSummary.h>
#include <rbpf/plugin/FilterRegistry.h>
#include <rbpf/run/MapOutputs.h>
#include <rbpf/run/Report.h>
#include <rbpf/run/ResourceUsage.h>
#include <rbpf/run/SessionFile.h>
#include <rbpf/run/StepCache.h>

#include <malloc.h>

#include <filesystem>
#include <utility>

namespace rbpf::run {

namespace {

ParamSet resolve(const MapConfig& config, const plugin::FilterRegistry& registry) {
    return config.resolveParams(registry.filterParams(config.filter));
}

}  // namespace

std::unique_ptr<Session> Session::openLog(const std::string& path, const MapConfig& config,
                                          std::shared_ptr<const plugin::FilterRegistry> registry,
                                          const SessionOptions& options) {
    if (options.checkpoint_every == 0) {
        if (options.read_ahead) throw ConfigError("Session: read_ahead needs checkpoints");
        return std::make_unique<Session>(io::openSource(path, config.source), path, config,
                                         std::move(registry), options);
    }
    auto summarizing =
        std::make_unique<io::SummarizingSource>(io::openSource(path, config.source), path);
    auto cache = std::make_shared<StepCache>(std::move(summarizing));
    std::unique_ptr<io::LogSummary> summary;
    std::string input_error;
    if (options.read_ahead) {
        try {
            cache->readAll();
        } catch (const IoError& e) {
            // As step() does: the Steps read before a cut or a corrupt record are kept.
            if (cache->cached() == 0 || config.source.limits.strict) throw;
            input_error = e.what();
        }
        summary = std::make_unique<io::LogSummary>(
            static_cast<const io::SummarizingSource&>(cache->source()).summary());
    }
    std::unique_ptr<Session> s(
        new Session(std::move(cache), path, config, std::move(registry), options));
    s->summary_ = std::move(summary);
    s->input_error_ = input_error;
    return s;
}

std::unique_ptr<Session> Session::resume(const SessionFile& saved, const std::string& file,
                                         std::shared_ptr<const plugin::FilterRegistry> registry,
                                         const SessionOptions& options, const ResumeOptions& how) {
    if (!registry->contains(saved.filter))
        throw ConfigError(file + ": saved from a run of filter '" + saved.filter +
                          "', which this rbpf does not have (rbpf filters lists those it has)");
    if (saved.rbpf_version != RBPF_VERSION && how.warn)
        how.warn(file + ": saved by rbpf " + saved.rbpf_version +
                 ", this is rbpf " RBPF_VERSION
                 ": the run goes on, but may differ from one made by a single version");
    MapConfig config;
    config.applyYamlText(saved.config_yaml, file + ": its configuration");
    config.reference = saved.reference;
    config.source.warn = how.warn;
    auto s = openLog(how.log.empty() ? saved.input : how.log, config, std::move(registry), options);
    s->restore(saved, file);
    return s;
}

void Session::restore(const SessionFile& saved, const std::string& file) {
    runner_->replay(saved.steps);
    BinaryReader in(saved.engine_state, file + ": the filter's state");
    runner_->engine().readState(in);
    if (in.left() != 0) in.fail("the filter left " + std::to_string(in.left()) + " bytes unread");
    first_runs_ = processed();
    resumed_from_ = file;
    resumed_at_ = processed();
    if (options_.checkpoint_every > 0) checkpoint();
}

std::unique_ptr<Session> Session::overSteps(std::shared_ptr<StepCache> steps,
                                            const MapConfig& config,
                                            std::shared_ptr<const plugin::FilterRegistry> registry,
                                            const SessionOptions& options) {
    if (!steps || options.checkpoint_every == 0)
        throw ConfigError("Session::overSteps: needs Steps and checkpoints");
    const std::string input = steps->name();
    return std::unique_ptr<Session>(
        new Session(std::move(steps), input, config, std::move(registry), options));
}

Session::Session(std::string input, const MapConfig& config,
                 std::shared_ptr<const plugin::FilterRegistry> registry,
                 const SessionOptions& options, std::unique_ptr<SessionExtension> extension)
    : config_(config),
      input_(std::move(input)),
      registry_(std::move(registry)),
      options_(options),
      extension_(std::move(extension)),
      created_(std::chrono::steady_clock::now()) {
    params_ = resolve(config_, *registry_);
}

Session::Session(std::unique_ptr<io::Source> source, std::string input, const MapConfig& config,
                 std::shared_ptr<const plugin::FilterRegistry> registry,
                 const SessionOptions& options, std::unique_ptr<SessionExtension> extension)
    : Session(std::move(input), config, std::move(registry), options, std::move(extension)) {
    if (options_.checkpoint_every > 0) {
        cache_ = std::make_shared<StepCache>(std::move(source));
        createRunnerOverCache();
    } else {
        createRunner(std::move(source));
    }
}

Session::Session(std::shared_ptr<StepCache> cache, std::string input, const MapConfig& config,
                 std::shared_ptr<const plugin::FilterRegistry> registry,
                 const SessionOptions& options)
    : Session(std::move(input), config, std::move(registry), options, nullptr) {
    cache_ = std::move(cache);
    createRunnerOverCache();
}

Session::~Session() = default;

void Session::createRunner(std::unique_ptr<io::Source> source) {
    filter::EngineConfig engine;
    engine.particles = config_.particles;
    engine.seed = config_.seed;
    engine.params = params_;
    runner_ =
        std::make_unique<Runner>(std::move(source), registry_->create(config_.filter, engine));
    at_end_ = false;
}

void Session::createRunnerOverCache() {
    auto source = std::make_unique<CachedSource>(cache_);
    cursor_ = source.get();
    createRunner(std::move(source));
    checkpoints_.clear();
    checkpoint();
}

void Session::checkpoint() {
    const std::size_t n = processed();
    if (checkpoints_.count(n)) return;
    if (auto state = runner_->engine().saveState()) checkpoints_[n] = std::move(state);
}

std::optional<filter::StepStats> Session::step() {
    if (at_end_) return std::nullopt;
    if (!extension_ && stopRequested()) {
        at_end_ = true;
        return std::nullopt;
    }
    std::optional<filter::StepStats> stats;
    try {
        stats = runner_->step();
    } catch (const IoError& e) {
        // A log cut short or corrupt part-way (a source error; the engine's are RuntimeErrors):
        // what was read before it is kept and the run ends there, unless source.strict. A device
        // source and a run that read nothing yet fail as before.
        if (processed() == 0 || config_.source.limits.strict || extension_) throw;
        input_error_ = e.what();
        at_end_ = true;
        return std::nullopt;
    }
    if (!stats) {
        at_end_ = true;
        return std::nullopt;
    }
    const std::size_t n = processed();
    if (n > first_runs_) {
        first_runs_ = n;
        if (extension_) extension_->onStep(runner_->record(), *stats);
    }
    if (options_.checkpoint_every > 0 && n % options_.checkpoint_every == 0) checkpoint();
    return stats;
}

void Session::seek(std::size_t steps) {
    if (!cursor_) throw RuntimeError("this run keeps no checkpoints: it cannot seek");
    if (steps > processed()) {
        play(steps);
        return;
    }
    playing_ = false;
    auto it = checkpoints_.upper_bound(steps);
    if (it == checkpoints_.begin()) {
        // This engine cannot save states: the only way back is a new engine from step 0.
        createRunnerOverCache();
    } else {
        --it;
        const std::size_t at = it->first;
        runner_->engine().restoreState(*it->second);
        std::shared_ptr<const io::Step> last;
        if (at > 0) {
            if (auto s = cache_->at(at - 1)) last = std::make_shared<const io::Step>(std::move(*s));
        }
        runner_->rewindRecord(at, std::move(last));
        cursor_->rewind(at);
        at_end_ = false;
    }
    while (processed() < steps && step()) {
    }
}

void Session::restart(const MapConfig& config) {
    if (!cursor_) throw RuntimeError("this run keeps no checkpoints: it cannot restart");
    MapConfig next = config;
    next.source = config_.source;  // the same Steps: they were read with the first options
    ParamSet params = resolve(next, *registry_);
    config_ = std::move(next);
    params_ = std::move(params);
    playing_ = false;
    createRunnerOverCache();
}

std::string Session::whyNotSavable() const {
    if (extension_) return "a live run cannot be saved as a session: open its recording as a log";
    if (!runner_->engine().canWriteState())
        return "filter " + config_.filter +
               " cannot save its state in a session (its state is MRPT's own); basic, "
               "gaussian-resampling and annealed-ga can";
    return {};
}

void Session::save(const std::string& path) const {
    if (const std::string why = whyNotSavable(); !why.empty()) throw RuntimeError(why);
    SessionFile f;
    f.rbpf_version = RBPF_VERSION;
    f.filter = config_.filter;
    f.particles = config_.particles;
    f.seed = config_.seed;
    f.config_yaml = config_.toYaml(params_);
    f.reference = config_.reference;
    f.input = std::filesystem::absolute(input_).lexically_normal().string();
    f.steps = runner_->record().steps;
    BinaryWriter state;
    runner_->engine().writeState(state);
    f.engine_state = state.take();
    writeSessionFile(path, f);
}

void Session::setSpeed(double factor) {
    speed_ = factor;
    pacing_started_ = false;
}

void Session::play(std::size_t until) {
    target_ = until;
    playing_ = !at_end_;
    pacing_started_ = false;
}

std::optional<double> Session::advance(double now_s) {
    if (!playing_) return std::nullopt;
    // Pacing is anchored at the Step processed last when play starts (or the speed changes),
    // or at the first Step when none was processed yet: it is due at once.
    if (!pacing_started_ && lastStep()) {
        pacing_.start(lastStep()->timestamp, now_s, speed_ > 0.0 ? speed_ : 1.0);
        pacing_started_ = true;
    }
    const bool more = step().has_value();
    if (!more || (target_ > 0 && processed() >= target_)) {
        playing_ = false;
        return std::nullopt;
    }
    if (!pacing_started_) {
        pacing_.start(lastStep()->timestamp, now_s, speed_ > 0.0 ? speed_ : 1.0);
        pacing_started_ = true;
    }
    if (speed_ <= 0.0) return 0.0;
    return pacing_.wait(lastStep()->timestamp, now_s);
}

void Session::requestStop(const std::string& reason) {
    {
        std::lock_guard<std::mutex> lock(stop_mutex_);
        stop_requested_ = true;
        if (stop_reason_.empty()) stop_reason_ = reason;
    }
    if (extension_) extension_->stopSource();
}

bool Session::stopRequested() const {
    std::lock_guard<std::mutex> lock(stop_mutex_);
    return stop_requested_;
}

std::string Session::stopReason() const {
    {
        std::lock_guard<std::mutex> lock(stop_mutex_);
        if (!stop_reason_.empty()) return stop_reason_;
    }
    if (extension_) {
        std::string r = extension_->stopReason();
        if (!r.empty()) return r;
    }
    if (!input_error_.empty()) return "input ended early: " + input_error_;
    return "source ended";
}

double Session::elapsedSeconds() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - created_).count();
}

void Session::finish(const std::string& dir) { finish(dir, false); }

void Session::finishAndRelease(const std::string& dir) { finish(dir, true); }

void Session::finish(const std::string& dir, bool release_filter) {
    playing_ = false;
    if (extension_) {
        requestStop();
        while (step()) {
        }
        extension_->sourceEnded();
    }
    const double wall = elapsedSeconds();
    if (processed() == 0) throw IoError(input_ + ": no laser scans to map");
    const auto final_state = runner_->engine().snapshot();
    const auto memory = runner_->engine().memory();
    if (release_filter) {
        // The snapshot owns the best particle's map; every other map goes now. malloc keeps
        // freed small blocks resident: its free pages go back to the system before the map
        // files allocate theirs.
        runner_->releaseEngine();
        malloc_trim(0);
    }
    // A map file that cannot be written does not cost the report or the extension's files
    // (a live run's recording): they are written, then the failure is reported.
    std::string outputs_error;
    try {
        // On the filter's threads (its `threads` parameter; one per core for a filter without).
        const auto& values = params_.values();
        const unsigned threads =
            values.count("threads") ? static_cast<unsigned>(params_.getInt("threads")) : 0u;
        writeMapOutputs(dir, *final_state, runner_->record(), config_, input_, threads);
    } catch (const IoError& e) {
        outputs_error = e.what();
    }

    ReportInputs report;
    report.input = input_;
    report.config = &config_;
    report.params = &params_;
    report.record = &runner_->record();
    report.memory = memory;
    report.usage = currentResourceUsage();
    report.wall_seconds = wall;
    report.stop_reason = stopReason();
    report.resumed_from = resumed_from_;
    report.resumed_at = resumed_at_;
    try {
        writeTextFile((std::filesystem::path(dir) / "report.json").string(),
                      buildReportJson(report));
    } catch (const IoError& e) {
        if (outputs_error.empty()) throw;
        outputs_error += "; " + std::string(e.what());
    }
    if (extension_) extension_->finish(dir, *this);
    if (!outputs_error.empty()) throw IoError(outputs_error);
}

}  // namespace rbpf::run
