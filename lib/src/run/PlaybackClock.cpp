#include <rbpf/run/PlaybackClock.h>

#include <algorithm>

namespace rbpf::run {

void PlaybackClock::start(double t, double now_s, double speed) {
    anchor_t_ = last_t_ = t;
    anchor_wall_ = now_s;
    speed_ = speed;
}

double PlaybackClock::wait(double t, double now_s) {
    const double gap = t - last_t_;
    if (gap < 0.0 || gap > kMaxGapS) {
        start(t, now_s, speed_);
        return 0.0;
    }
    last_t_ = t;
    const double w = anchor_wall_ + (t - anchor_t_) / speed_ - now_s;
    if (w > kMaxWaitS) {
        start(t, now_s + kMaxWaitS, speed_);
        return kMaxWaitS;
    }
    return std::max(w, 0.0);
}

}  // namespace rbpf::run
