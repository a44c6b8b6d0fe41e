#pragma once
// Threads kept alive between many short rounds of work (the pixel fast search hands a round
// over every output frame, tens of microseconds apart: starting threads per round would cost
// more than the round). A round's tasks are taken one at a time by whichever threads are
// running, the caller's included, so a thread the system has paused holds the round up by at
// most the task it took. Waiting threads spin a little before they sleep (a futex wake-up can
// take as long as a round).
#include <atomic>
#include <cstdint>
#include <functional>
#include <thread>
#include <vector>

namespace motex {

class ThreadPool {
public:
    // `threads` workers in all, the caller of run() being worker 0 (so 1 starts no thread).
    // When the system refuses a thread the pool makes do with the caller alone (size() 1).
    explicit ThreadPool(int threads);
    ~ThreadPool();  // stops and joins the threads
    ThreadPool(const ThreadPool&) = delete;
    ThreadPool& operator=(const ThreadPool&) = delete;

    int size() const { return static_cast<int>(m_threads.size()) + 1; }

    // Runs task(index, worker) once for every index in [0, count), worker in [0, size()), and
    // returns when all have finished. Tasks of one worker run one after another, in increasing
    // index; which worker takes which index is not fixed. The caller's thread only.
    void run(int count, const std::function<void(int task, int worker)>& task);

private:
    void serve(int worker);
    void take_tasks(int worker);
    int take(std::uint32_t round);
    void wait_until_idle();
    void stop();

    std::vector<std::thread> m_threads;
    const std::function<void(int, int)>* m_task = nullptr;  // this round's; set before it opens
    // Each tagged with the round, so a thread that wakes late takes no task of the next one.
    std::atomic<std::uint64_t> m_ticket{0};  // round << 32 | next task
    std::atomic<std::uint64_t> m_limit{0};   // round << 32 | its task count
    std::atomic<int> m_inside{0};            // threads between their first take and their last task
    std::atomic<unsigned> m_generation{0};   // bumped to wake the threads
    std::atomic<bool> m_stop{false};
    std::uint32_t m_round = 0;
};

}  // namespace motex
