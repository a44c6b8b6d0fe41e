// core/thread_pool.h: many short rounds of tasks on threads kept alive.
#include <atomic>
#include <catch2/catch.hpp>
#include <cstdint>
#include <thread>
#include <vector>

#include "core/thread_pool.h"

using namespace motex;

namespace {

// Per task a value that depends on the round and the index only (not on the worker).
std::uint64_t task_value(int round, int index) {
    return (static_cast<std::uint64_t>(index) + 1) * 0x9e3779b97f4a7c15ull ^ static_cast<std::uint64_t>(round);
}

// The per-round results of `rounds` rounds of `count` tasks on a pool of `threads`.
std::vector<std::uint64_t> run_rounds(int threads, int rounds, int count) {
    ThreadPool pool(threads);
    std::vector<std::uint64_t> results(static_cast<std::size_t>(rounds * count), 0);
    for (int round = 0; round < rounds; ++round)
        pool.run(count, [&](int task, int) {
            results[static_cast<std::size_t>(round * count + task)] = task_value(round, task);
        });
    return results;
}

// Counts the threads that ran a task and have since exited: a thread_local's destructor runs
// when its thread ends, before a join of it returns.
std::atomic<int> g_exited{0};
struct ExitCounter {
    bool used = false;
    ~ExitCounter() {
        if (used) g_exited.fetch_add(1);
    }
};
thread_local ExitCounter t_exit_counter;

}  // namespace

TEST_CASE("thread pool runs every task exactly once", "[thread_pool]") {
    for (int threads : {1, 2, 4}) {
        ThreadPool pool(threads);
        REQUIRE(pool.size() >= 1);
        REQUIRE(pool.size() <= threads);
        INFO(threads << " threads asked, " << pool.size() << " running");
        // Rounds of different sizes, many of them short (the pixel search's case: a round per frame).
        for (int round = 0; round < 500; ++round) {
            const int count = 1 + (round * 7) % 40;
            std::vector<std::atomic<int>> runs(static_cast<std::size_t>(count));
            std::atomic<int> bad_worker{0};
            pool.run(count, [&](int task, int worker) {
                runs[static_cast<std::size_t>(task)].fetch_add(1);
                if (worker < 0 || worker >= pool.size()) bad_worker.fetch_add(1);
            });
            int wrong = 0;
            for (const std::atomic<int>& r : runs) wrong += r.load() != 1 ? 1 : 0;
            REQUIRE(wrong == 0);
            REQUIRE(bad_worker.load() == 0);
        }
        pool.run(0, [](int, int) { FAIL("a round of no tasks runs none"); });
    }
}

TEST_CASE("thread pool results do not depend on the thread count", "[thread_pool]") {
    const std::vector<std::uint64_t> one = run_rounds(1, 50, 33);
    CHECK(run_rounds(2, 50, 33) == one);
    CHECK(run_rounds(3, 50, 33) == one);
    CHECK(one[33 + 5] == task_value(1, 5));
}

TEST_CASE("thread pool uses its threads and joins them when destroyed", "[thread_pool]") {
    g_exited.store(0);
    int size = 0;
    {
        ThreadPool pool(3);
        size = pool.size();
        // As many tasks as workers, each waiting until all have started: no worker can take a
        // second, so every thread runs one.
        std::atomic<int> started{0};
        std::atomic<int> on_caller{0};
        const auto caller = std::this_thread::get_id();
        pool.run(size, [&](int, int worker) {
            t_exit_counter.used = std::this_thread::get_id() != caller;
            if (worker == 0) on_caller.fetch_add(std::this_thread::get_id() == caller ? 1 : 0);
            started.fetch_add(1);
            while (started.load() < size) std::this_thread::yield();
        });
        CHECK(started.load() == size);
        CHECK(on_caller.load() == 1);  // worker 0 is the caller
        CHECK(g_exited.load() == 0);   // the threads live on between rounds
    }
    // Every thread the pool started has ended by the time its destructor returned.
    CHECK(g_exited.load() == size - 1);
    INFO("pool of " << size);
    CHECK(size == 3);  // the test machine grants 3 threads
}
