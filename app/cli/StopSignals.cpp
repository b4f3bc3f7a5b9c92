#include "StopSignals.h"

#include <pthread.h>

#include <ctime>

namespace rbpf::cli {

StopSignals::StopSignals() {
    sigemptyset(&set_);
    sigaddset(&set_, SIGINT);
    sigaddset(&set_, SIGTERM);
    pthread_sigmask(SIG_BLOCK, &set_, &before_);
}

int StopSignals::taken() {
    if (taken_ == 0 && !released_) {
        const timespec now{0, 0};
        const int sig = sigtimedwait(&set_, nullptr, &now);
        if (sig > 0) {
            taken_ = sig;
            release();
        }
    }
    return taken_;
}

void StopSignals::release() {
    if (released_) return;
    released_ = true;
    pthread_sigmask(SIG_SETMASK, &before_, nullptr);
}

}  // namespace rbpf::cli
