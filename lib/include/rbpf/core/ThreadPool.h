#pragma once

// A fixed set of worker threads, started once and reused for every call (an engine makes one
// and runs its per-particle work on it at every step). Not a queue: one forEach() at a time, from
// the thread that owns the pool.

#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace rbpf {

class ThreadPool {
   public:
    /// `threads` in all, the caller's among them (so threads - 1 workers); 0: one per core
    /// (std::thread::hardware_concurrency()).
    explicit ThreadPool(unsigned threads);
    ~ThreadPool();
    ThreadPool(const ThreadPool&) = delete;
    ThreadPool& operator=(const ThreadPool&) = delete;

    unsigned threads() const { return static_cast<unsigned>(workers_.size()) + 1; }

    /// Calls fn(i) for every i in [0, n), on the caller's thread and the workers; returns when
    /// every call has returned. [0, n) is cut into one run of consecutive indices per thread:
    /// each thread takes the indices of its own run first (so a call with the same n gives
    /// thread t the same indices as the call before, and the data index i works on stays in
    /// that thread's caches), then those left in the others' runs. When calls throw, the
    /// exception of the lowest index is rethrown (the same whatever the thread count).
    void forEach(std::size_t n, const std::function<void(std::size_t)>& fn);

    /// The thread count `threads` stands for (0: the cores).
    static unsigned resolve(unsigned threads);

   private:
    void work(unsigned t);
    /// Thread t's part of the call in progress: its own run, then what is left of the others.
    void runIndices(unsigned t);

    std::vector<std::thread> workers_;
    std::mutex mutex_;
    std::condition_variable start_, done_;
    std::size_t generation_ = 0;  ///< under mutex_: counts forEach() calls
    bool stopping_ = false;       ///< under mutex_
    std::size_t running_ = 0;     ///< under mutex_: workers still in this call

    /// One thread's run of indices: the next to take (taken by fetch_add, by any thread) and
    /// its end. On a cache line of its own: every thread writes its own run's `next`.
    struct alignas(64) Run {
        std::atomic<std::size_t> next{0};
        std::size_t end = 0;
    };
    // The call in progress (set under mutex_ before the workers are woken).
    const std::function<void(std::size_t)>* fn_ = nullptr;
    std::vector<Run> runs_;  ///< one per thread, [0] the caller's
    std::exception_ptr error_;
    std::size_t error_index_ = 0;
};

}  // namespace rbpf
