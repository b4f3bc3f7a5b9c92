#pragma once

#include <rbpf/core/Errors.h>
#include <rbpf/core/Params.h>
#include <rbpf/filter/Snapshot.h>
#include <rbpf/filter/StepStats.h>
#include <rbpf/io/Step.h>

#include <cstdint>
#include <functional>
#include <memory>

namespace rbpf {
class BinaryReader;
class BinaryWriter;
}  // namespace rbpf

namespace rbpf::filter {

/// What every engine is created from: the particle count, the seed and the filter's
/// parameters (complete and validated against the filter's ParamSpec list).
struct EngineConfig {
    std::size_t particles = 30;
    std::uint64_t seed = 1;
    ParamSet params;
};

/// Memory figures an engine reports (report.json "memory").
struct MemoryStats {
    double map_bytes_per_particle =
        0.0;  ///< bytes of map storage / particles (shared counted once)
    double map_bytes_total = 0.0;
};

/// An engine's whole filter state at one step, opaque to everyone but the engine that saved it.
class EngineState {
   public:
    virtual ~EngineState() = default;
};

/// A SLAM filter: consumes Steps, hands out Snapshots. Not thread-safe: one owner (the Runner).
class Engine {
   public:
    virtual ~Engine() = default;
    /// Processes one Step. Throws RuntimeError on internal failure; per-scan conditions are flags.
    virtual StepStats process(const io::Step& step) = 0;
    /// The current state, built on demand (cost ~ one grid conversion).
    virtual std::shared_ptr<const Snapshot> snapshot() const = 0;
    /// The same for display, many times a second: an engine with Snapshot::grid may leave
    /// `map` null and skip the conversion (the GUI draws the tiles that changed).
    virtual std::shared_ptr<const Snapshot> viewSnapshot() const { return snapshot(); }
    virtual MemoryStats memory() const { return {}; }

    /// Checkpoints for seeking back (the GUI keeps one every K steps, then replays): the state
    /// after the last process() call, or nullptr when this engine cannot save one.
    virtual std::shared_ptr<const EngineState> saveState() const { return nullptr; }
    /// Returns to a state this engine (or one created with the same config) saved. Throws
    /// RuntimeError for a state of another kind.
    virtual void restoreState(const EngineState& /*state*/) {
        throw RuntimeError("this filter cannot restore a saved state");
    }

    /// Session files (run/SessionFile.h): whether writeState() works for this engine.
    virtual bool canWriteState() const { return false; }
    /// Writes the state after the last process() call, bit for bit, for readState() of an
    /// engine created with the same config. RuntimeError when !canWriteState().
    virtual void writeState(BinaryWriter& /*out*/) const {
        throw RuntimeError("this filter cannot save its state");
    }
    /// Reads what writeState() wrote: from here the engine goes on as the saved one would.
    /// IoError for data this engine did not write (BinaryReader::fail).
    virtual void readState(BinaryReader& /*in*/) {
        throw RuntimeError("this filter cannot restore a saved state");
    }
};

/// Engines from plugins must be destroyed by their plugin: the deleter carries that.
using EnginePtr = std::unique_ptr<Engine, std::function<void(Engine*)>>;

}  // namespace rbpf::filter
