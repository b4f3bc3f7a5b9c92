#pragma once

// A fixed set of worker threads, started once and reused for every call (an engine makes one
// and runs its per-particle work on it at every step). Not a queue: one forEach() at a time, from
// the thread that owns the pool.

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

    /// Calls fn(i) for every i in [0, n), on the caller's thread and the workers, each index
    /// taken by whichever thread is free next; returns when every call has returned. When calls
    /// throw, the exception of the lowest index is rethrown (the same whatever the thread count).
    void forEach(std::size_t n, const std::function<void(std::size_t)>& fn);

    /// The thread count `threads` stands for (0: the cores).
    static unsigned resolve(unsigned threads);

   private:
    void work();
    void runIndices();

    std::vector<std::thread> workers_;
    std::mutex mutex_;
    std::condition_variable start_, done_;
    std::size_t generation_ = 0;  ///< under mutex_: counts forEach() calls
    bool stopping_ = false;       ///< under mutex_
    std::size_t running_ = 0;     ///< under mutex_: workers still in this call

    // The call in progress (set under mutex_ before the workers are woken).
    const std::function<void(std::size_t)>* fn_ = nullptr;
    std::size_t n_ = 0;
    std::size_t next_ = 0;  ///< under mutex_: the next index to take
    std::exception_ptr error_;
    std::size_t error_index_ = 0;
};

}  // namespace rbpf
