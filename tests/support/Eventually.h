#pragma once

// Waiting on a condition in tests: polls every 2 ms, a timeout is a failure of the caller's
// assertion, never a retry.

#include <chrono>
#include <functional>
#include <thread>

namespace rbpf::test {

/// Polls `cond` every 2 ms for at most `timeout_s`; true when it held.
inline bool eventually(const std::function<bool()>& cond, double timeout_s) {
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
    while (std::chrono::steady_clock::now() < end) {
        if (cond()) return true;
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    return cond();
}

}  // namespace rbpf::test
