#pragma once

namespace rbpf::run {

/// Real-time pacing of a log: the Step at log time t is due (t - t_anchor) / speed seconds after
/// the anchor. Logs whose clocks misbehave still play at the log's pace:
/// - a Step older than the one before it (intel's clock steps back 4 times), or more than
///   kMaxGapS newer (infinite-corridor's jumps by 4.3e9 s), is due at once and re-anchors pacing
///   at itself;
/// - a Step due more than kMaxWaitS away (a long pause, or slow motion) waits kMaxWaitS and
///   re-anchors pacing at itself.
/// Times are seconds; the wall clock is passed in, so the pacing is a pure function of it.
class PlaybackClock {
   public:
    static constexpr double kMaxWaitS = 10.0;
    static constexpr double kMaxGapS = 60.0;

    /// Starts pacing at speed factor `speed` (> 0) from the Step at log time t, at wall time
    /// now_s.
    void start(double t, double now_s, double speed);
    /// Seconds from now_s until the Step at log time t is due (0 when it is already).
    double wait(double t, double now_s);

   private:
    double anchor_t_ = 0.0;
    double anchor_wall_ = 0.0;
    double last_t_ = 0.0;
    double speed_ = 1.0;
};

}  // namespace rbpf::run
