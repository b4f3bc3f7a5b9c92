#include <rbpf/core/ThreadPool.h>

#include <algorithm>

namespace rbpf {

unsigned ThreadPool::resolve(unsigned threads) {
    if (threads > 0) return threads;
    return std::max(1u, std::thread::hardware_concurrency());
}

ThreadPool::ThreadPool(unsigned threads) : runs_(resolve(threads)) {
    const auto total = static_cast<unsigned>(runs_.size());
    workers_.reserve(total - 1);
    for (unsigned t = 1; t < total; ++t) workers_.emplace_back([this, t] { work(t); });
}

ThreadPool::~ThreadPool() {
    {
        std::lock_guard<std::mutex> lock(mutex_);
        stopping_ = true;
    }
    start_.notify_all();
    for (auto& w : workers_) w.join();
}

void ThreadPool::runIndices(unsigned t) {
    const auto count = static_cast<unsigned>(runs_.size());
    for (unsigned k = 0; k < count; ++k) {
        Run& run = runs_[(t + k) % count];
        for (;;) {
            const std::size_t i = run.next.fetch_add(1, std::memory_order_relaxed);
            if (i >= run.end) break;
            try {
                (*fn_)(i);
            } catch (...) {
                std::lock_guard<std::mutex> lock(mutex_);
                if (!error_ || i < error_index_) {
                    error_ = std::current_exception();
                    error_index_ = i;
                }
            }
        }
    }
}

void ThreadPool::work(unsigned t) {
    std::size_t seen = 0;
    for (;;) {
        {
            std::unique_lock<std::mutex> lock(mutex_);
            start_.wait(lock, [&] { return stopping_ || generation_ != seen; });
            if (stopping_) return;
            seen = generation_;
        }
        runIndices(t);
        {
            std::lock_guard<std::mutex> lock(mutex_);
            --running_;
        }
        done_.notify_one();
    }
}

void ThreadPool::forEach(std::size_t n, const std::function<void(std::size_t)>& fn) {
    if (workers_.empty() || n < 2) {
        for (std::size_t i = 0; i < n; ++i) fn(i);
        return;
    }
    {
        std::lock_guard<std::mutex> lock(mutex_);
        fn_ = &fn;
        const std::size_t count = runs_.size();
        for (std::size_t t = 0; t < count; ++t) {
            runs_[t].next.store(n * t / count, std::memory_order_relaxed);
            runs_[t].end = n * (t + 1) / count;
        }
        error_ = nullptr;
        running_ = workers_.size();
        ++generation_;
    }
    start_.notify_all();
    runIndices(0);
    std::exception_ptr error;
    {
        std::unique_lock<std::mutex> lock(mutex_);
        done_.wait(lock, [&] { return running_ == 0; });
        fn_ = nullptr;
        error = error_;
        error_ = nullptr;
    }
    if (error) std::rethrow_exception(error);
}

}  // namespace rbpf
