#pragma once
// How a caller steers a synthesis run from another thread: it can cancel the run, and read
// how far it has come. The run checks `step` once per output frame (or piece, or stride),
// so a cancel is seen within one frame's work, not at the end of a stage.
#include <atomic>

#include "core/error.h"

namespace motex {

class RunControl {
public:
    // Any thread.
    void cancel() { m_cancelled.store(true, std::memory_order_relaxed); }
    bool cancelled() const { return m_cancelled.load(std::memory_order_relaxed); }
    double progress() const { return m_progress.load(std::memory_order_relaxed); }  // 0 .. 1

    // The running thread only. The stage about to run covers [begin, end) of the whole run;
    // step(done, total) moves the progress through it and says whether to go on.
    void enter_stage(double begin, double end) {
        m_stage_begin = begin;
        m_stage_end = end;
        m_progress.store(begin, std::memory_order_relaxed);
    }
    [[nodiscard]] bool step(long long done, long long total) {
        const double share = total > 0 ? static_cast<double>(done) / static_cast<double>(total) : 1.0;
        m_progress.store(m_stage_begin + (m_stage_end - m_stage_begin) * share, std::memory_order_relaxed);
        return !cancelled();
    }

private:
    std::atomic<bool> m_cancelled{false};
    std::atomic<double> m_progress{0.0};
    double m_stage_begin = 0.0, m_stage_end = 1.0;
};

// What a cancelled run returns (the app tells it apart from a real failure by is_cancelled).
inline Error cancelled_error() { return Error{"", 0, 0, "cancelled"}; }
inline bool is_cancelled(const Error& error) { return error.file.empty() && error.message == "cancelled"; }

}  // namespace motex
