#pragma once

// Steps read from a log, kept in memory so a Session can replay them after seeking back
// (restore a checkpoint, then feed the cached Steps again) without re-reading the file, and so
// two Sessions (a comparison of two filters) can share one reading.

#include <rbpf/io/Source.h>

#include <cstddef>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

namespace rbpf::run {

/// Owns the real Source and every Step read so far. Thread-safe (one mutex): the Sessions of a
/// comparison read it from two threads.
class StepCache {
   public:
    explicit StepCache(std::unique_ptr<io::Source> source);

    /// Step `index` (0-based), reading from the source as needed; nullopt past the end.
    /// Throws what the source throws (IoError naming file and line).
    std::optional<io::Step> at(std::size_t index);
    /// Steps read so far.
    std::size_t cached() const;
    /// Reads the source to its end; returns the number of Steps.
    std::size_t readAll();
    /// The Source the Steps are read from (to ask it about what it read: io::SummarizingSource).
    /// Not to be read from directly; lock-free, so only once readAll() returned or by the
    /// thread that reads.
    const io::Source& source() const { return *source_; }
    double progress() const;
    std::string name() const;

   private:
    void readUpTo(std::size_t index);  ///< under mutex_

    mutable std::mutex mutex_;
    std::unique_ptr<io::Source> source_;
    std::vector<io::Step> steps_;
    bool ended_ = false;
};

/// A Source over a StepCache with its own cursor: what a Session's Runner owns. rewind() moves
/// the cursor (the Session keeps a raw pointer next to the Runner that owns this).
class CachedSource : public io::Source {
   public:
    explicit CachedSource(std::shared_ptr<StepCache> cache) : cache_(std::move(cache)) {}

    std::optional<io::Step> next() override;
    double progress() const override { return cache_->progress(); }
    std::string name() const override { return cache_->name(); }

    /// The next call to next() returns Step `index`.
    void rewind(std::size_t index) { cursor_ = index; }
    std::size_t cursor() const { return cursor_; }

   private:
    std::shared_ptr<StepCache> cache_;
    std::size_t cursor_ = 0;
};

}  // namespace rbpf::run
