#include <rbpf/run/Runner.h>

#include <rbpf/core/Errors.h>

#include <cstdio>
#include <string>
#include <utility>

namespace rbpf::run {

Runner::Runner(std::unique_ptr<io::Source> source, filter::EnginePtr engine)
    : source_(std::move(source)), engine_(std::move(engine)) {}

std::optional<filter::StepStats> Runner::step() {
    std::optional<io::Step> s = source_->next();
    if (!s) return std::nullopt;
    filter::StepStats stats;
    try {
        stats = engine_->process(*s);
    } catch (const RuntimeError& e) {
        // Name the step: which scan of which input the engine could not process.
        char at[64];
        std::snprintf(at, sizeof at, " (t = %.3f s)", s->timestamp);
        throw RuntimeError(source_->name() + ": step " + std::to_string(s->index + 1) + at + ": " +
                           e.what());
    }
    append(std::move(*s), stats);
    return stats;
}

void Runner::append(io::Step step, const filter::StepStats& stats) {
    record_.steps.push_back(stats);
    record_.online.push_back({step.timestamp, stats.best_pose});
    record_.odometry.push_back({step.timestamp, step.odometry});
    record_.observations.push_back(step.observation);
    last_step_ = std::make_shared<const io::Step>(std::move(step));
}

void Runner::replay(const std::vector<filter::StepStats>& saved) {
    for (const filter::StepStats& stats : saved) {
        const std::size_t n = record_.steps.size() + 1;
        std::optional<io::Step> s = source_->next();
        if (!s)
            throw IoError(source_->name() + ": ends after " + std::to_string(n - 1) +
                          " scans, but the saved run had processed " +
                          std::to_string(saved.size()) + ": not the log it was saved from");
        if (s->timestamp != stats.timestamp) {
            char what[160];
            std::snprintf(what, sizeof what, "scan %zu is at t = %.6f s, the saved run's at %.6f s",
                          n, s->timestamp, stats.timestamp);
            throw IoError(source_->name() + ": " + what + ": not the log it was saved from");
        }
        append(std::move(*s), stats);
    }
}

void Runner::rewindRecord(std::size_t steps, std::shared_ptr<const io::Step> last) {
    last_step_ = std::move(last);
    if (steps >= record_.steps.size()) return;
    record_.steps.resize(steps);
    record_.online.resize(steps);
    record_.odometry.resize(steps);
    record_.observations.resize(steps);
}

}  // namespace rbpf::run
