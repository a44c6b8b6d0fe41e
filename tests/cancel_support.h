#pragma once
// Cancelling a run from another thread in the middle of its work and timing how long it takes
// to return: what the run-control tests of every method measure.
#include <atomic>
#include <chrono>
#include <thread>

#include "core/synth/run_control.h"

namespace motex::test {

// The bound a cancel must be seen within: 20 ms (the contract). An instrumented build spends
// most of that giving back the output's memory (a 20000-frame pixel run: 15 ms under
// AddressSanitizer, 0.3 ms without), so it is checked there against a looser bound.
#if defined(__SANITIZE_ADDRESS__)
constexpr double kCancelBoundMs = 100.0;
#else
constexpr double kCancelBoundMs = 20.0;
#endif

struct CancelledRun {
    bool finished_first = false;      // the run ended before it reached `cancel_at`
    bool cancelled = false;           // it returned cancelled_error()
    double progress_at_cancel = 0.0;  // where it was when cancelled
    double latency_ms = 0.0;          // from the cancel to the run returning
};

// Starts `run(control)` (returning a Result) on a thread, cancels it once its progress passes
// `cancel_at` and measures how long it takes to return after that.
template <class Run>
CancelledRun cancel_mid_run(Run run, double cancel_at) {
    using Clock = std::chrono::steady_clock;
    RunControl control;
    std::atomic<bool> done{false};
    Clock::time_point returned;
    bool cancelled = false;
    std::thread worker([&] {
        const auto result = run(control);
        returned = Clock::now();
        cancelled = !result.ok() && is_cancelled(result.error());
        done.store(true);
    });
    while (!done.load() && control.progress() <= cancel_at) std::this_thread::sleep_for(std::chrono::microseconds(50));
    CancelledRun out;
    out.finished_first = done.load();
    out.progress_at_cancel = control.progress();
    const Clock::time_point cancel_time = Clock::now();
    control.cancel();
    worker.join();
    out.cancelled = cancelled;
    out.latency_ms = std::chrono::duration<double, std::milli>(returned - cancel_time).count();
    return out;
}

// The best latency of `attempts` cancelled runs (each must have been cancelled in mid-run).
// On a loaded machine one attempt can lose its core for longer than the run needs to see the
// cancel, so a bound is checked on the best; `report` gets every attempt.
template <class Run, class Report>
double best_cancel_latency_ms(Run run, double cancel_at, int attempts, Report report) {
    double best = 1e9;
    for (int i = 0; i < attempts; ++i) {
        const CancelledRun attempt = cancel_mid_run(run, cancel_at);
        report(attempt);
        if (!attempt.finished_first && attempt.cancelled && attempt.latency_ms < best) best = attempt.latency_ms;
    }
    return best;
}

}  // namespace motex::test
