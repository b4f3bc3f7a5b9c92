// core/ThreadPool: every index is called once per forEach, on as many threads as asked, each
// thread first on its own run of indices, the pool is reused across calls, and a throwing call
// gives the exception of the lowest index.
#include <rbpf/core/ThreadPool.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <mutex>
#include <set>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

using rbpf::ThreadPool;

TEST(ThreadPool, CallsEveryIndexOnceOnTheThreadsItWasGiven) {
    for (const unsigned threads : {1u, 2u, 3u, 8u}) {
        ThreadPool pool(threads);
        EXPECT_EQ(pool.threads(), threads);
        for (int call = 0; call < 200; ++call) {
            const std::size_t n = static_cast<std::size_t>(call % 37);
            std::vector<std::atomic<int>> hits(n);
            std::mutex mutex;
            std::set<std::thread::id> ids;
            pool.forEach(n, [&](std::size_t i) {
                ++hits[i];
                std::lock_guard<std::mutex> lock(mutex);
                ids.insert(std::this_thread::get_id());
            });
            for (std::size_t i = 0; i < n; ++i) ASSERT_EQ(hits[i].load(), 1) << i;
            ASSERT_LE(ids.size(), threads);
        }
    }
}

TEST(ThreadPool, WorkersRunBesideTheCaller) {
    ThreadPool pool(2);
    // Index 0 waits until another thread has run index 1: only a second thread can release it.
    std::atomic<bool> other{false};
    const auto caller = std::this_thread::get_id();
    std::atomic<bool> ran_elsewhere{false};
    pool.forEach(2, [&](std::size_t i) {
        if (std::this_thread::get_id() != caller) ran_elsewhere = true;
        if (i == 1) other = true;
        for (int k = 0; k < 2000 && !other; ++k)
            std::this_thread::sleep_for(std::chrono::milliseconds(1));
    });
    EXPECT_TRUE(ran_elsewhere);
    EXPECT_TRUE(other);
}

TEST(ThreadPool, EachThreadTakesItsOwnRunOfIndicesFirst) {
    // Two threads, four indices: the caller's run is {0, 1}, the worker's {2, 3}. Index 0 waits
    // until 2 has started and 2 until 1 has: only the caller can then run 1, and the worker 2
    // (a pool handing out the next free index gives 1 to the worker while 0 waits).
    ThreadPool pool(2);
    const auto caller = std::this_thread::get_id();
    for (int call = 0; call < 20; ++call) {
        std::vector<std::atomic<bool>> started(4);
        std::vector<std::thread::id> ran(4);
        const auto waitFor = [&](std::size_t i) {
            for (int k = 0; k < 2000 && !started[i]; ++k)
                std::this_thread::sleep_for(std::chrono::milliseconds(1));
        };
        pool.forEach(4, [&](std::size_t i) {
            ran[i] = std::this_thread::get_id();
            started[i] = true;
            if (i == 0) waitFor(2);
            if (i == 2) waitFor(1);
        });
        EXPECT_EQ(ran[0], caller) << "call " << call;
        EXPECT_EQ(ran[1], caller) << "call " << call;
        EXPECT_NE(ran[2], caller) << "call " << call;
    }
}

TEST(ThreadPool, RethrowsTheExceptionOfTheLowestIndexAndStaysUsable) {
    for (const unsigned threads : {1u, 4u}) {
        ThreadPool pool(threads);
        try {
            pool.forEach(50, [](std::size_t i) {
                if (i % 7 == 3) throw std::runtime_error("index " + std::to_string(i));
            });
            FAIL() << "nothing thrown";
        } catch (const std::runtime_error& e) {
            EXPECT_EQ(std::string(e.what()), "index 3");
        }
        std::atomic<std::size_t> sum{0};
        pool.forEach(10, [&](std::size_t i) { sum += i; });
        EXPECT_EQ(sum.load(), 45u);
    }
}

TEST(ThreadPool, ZeroMeansOnePerCore) {
    EXPECT_EQ(ThreadPool::resolve(0), std::max(1u, std::thread::hardware_concurrency()));
    EXPECT_EQ(ThreadPool::resolve(3), 3u);
    EXPECT_EQ(ThreadPool(0).threads(), ThreadPool::resolve(0));
}
