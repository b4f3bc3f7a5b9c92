#pragma once
// SIGINT and SIGTERM as requests to stop, for `rbpf map` and `rbpf bench`: blocked from the
// constructor on (in every thread started after it, so neither can land in a worker thread),
// taken when the command polls between its steps or runs, and given back their default action
// once one was taken (a second signal then ends the process at once) or on release().

#include <csignal>

namespace rbpf::cli {

class StopSignals {
   public:
    StopSignals();
    ~StopSignals() { release(); }
    StopSignals(const StopSignals&) = delete;
    StopSignals& operator=(const StopSignals&) = delete;

    /// Polls without waiting: the signal taken (SIGINT or SIGTERM), or 0 while none came.
    int taken();
    /// The signal taken by an earlier taken(), without polling again.
    int received() const { return taken_; }
    /// Unblocks them (the mask as before the constructor).
    void release();

   private:
    sigset_t set_, before_;
    int taken_ = 0;
    bool released_ = false;
};

}  // namespace rbpf::cli
