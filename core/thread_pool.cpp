#include "core/thread_pool.h"

#include <system_error>

namespace motex {

namespace {

// Spins while busy() holds, a bounded number of times (the caller then sleeps).
template <class Busy>
void spin_while(Busy busy) {
    for (int i = 0; i < 20000 && busy(); ++i) {
#if defined(__x86_64__) || defined(__i386__)
        __builtin_ia32_pause();
#endif
    }
}

}  // namespace

ThreadPool::ThreadPool(int threads) {
    try {
        for (int worker = 1; worker < threads; ++worker) m_threads.emplace_back([this, worker] { serve(worker); });
    } catch (const std::system_error&) {
        stop();
    }
}

ThreadPool::~ThreadPool() { stop(); }

void ThreadPool::run(int count, const std::function<void(int task, int worker)>& task) {
    if (count <= 0) return;
    m_task = &task;
    ++m_round;
    // The limit before the ticket: a thread that sees this round's ticket sees its count.
    m_limit.store(std::uint64_t{m_round} << 32 | static_cast<std::uint32_t>(count));
    m_ticket.store(std::uint64_t{m_round} << 32);
    if (!m_threads.empty()) {
        m_generation.fetch_add(1);
        m_generation.notify_all();
    }
    take_tasks(0);
    wait_until_idle();
}

void ThreadPool::serve(int worker) {
    unsigned seen = 0;
    for (;;) {
        spin_while([&] { return m_generation.load(std::memory_order_acquire) == seen; });
        // A futex wait only when the spin ran out: wait() registers as a waiter even when it
        // returns at once, and a registered waiter makes the next wake a system call.
        if (m_generation.load() == seen) m_generation.wait(seen);
        seen = m_generation.load();
        if (m_stop.load()) return;
        take_tasks(worker);
    }
}

// A thread is inside from before its first take to after its last task: the round is over
// when none is inside and no task is left.
void ThreadPool::take_tasks(int worker) {
    m_inside.fetch_add(1);
    const auto round = static_cast<std::uint32_t>(m_ticket.load() >> 32);
    for (int i = take(round); i >= 0; i = take(round)) (*m_task)(i, worker);
    if (m_inside.fetch_sub(1) == 1) m_inside.notify_all();
}

int ThreadPool::take(std::uint32_t round) {
    const std::uint64_t limit = m_limit.load();
    if (static_cast<std::uint32_t>(limit >> 32) != round) return -1;
    const std::uint64_t count = limit & 0xffffffffu;
    std::uint64_t ticket = m_ticket.load();
    for (;;) {
        if (static_cast<std::uint32_t>(ticket >> 32) != round || (ticket & 0xffffffffu) >= count) return -1;
        if (m_ticket.compare_exchange_weak(ticket, ticket + 1)) return static_cast<int>(ticket & 0xffffffffu);
    }
}

void ThreadPool::wait_until_idle() {
    spin_while([&] { return m_inside.load() != 0; });
    for (int inside = m_inside.load(); inside != 0; inside = m_inside.load()) m_inside.wait(inside);
}

void ThreadPool::stop() {
    m_stop.store(true);
    m_generation.fetch_add(1);
    m_generation.notify_all();
    for (std::thread& t : m_threads) t.join();
    m_threads.clear();
}

}  // namespace motex
