#pragma once
// Live preview: synthesis runs on a worker thread so the UI never waits for it. Each request
// replaces the one waiting and cancels the one running (through core's RunControl, which
// also reports the running request's progress); only the newest request's result is ever
// handed back.
#include <chrono>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

#include "core/synth/synthesis.h"

namespace motex::app {

struct SynthesisRequest {
    std::vector<std::shared_ptr<const Motion>> clips;  // shared with the editor: never copied per request
    SynthesisSettings settings;
};

struct SynthesisOutcome {
    unsigned long long id = 0;  // the request it answers
    Result<SynthesisResult> result = Error{};
    double seconds = 0.0;  // wall time of the run
};

class SynthesisJob {
public:
    SynthesisJob();
    ~SynthesisJob();  // cancels the running request and joins the worker
    SynthesisJob(const SynthesisJob&) = delete;
    SynthesisJob& operator=(const SynthesisJob&) = delete;

    // Queues `request` (dropping an older queued one, cancelling a running one); returns its id.
    unsigned long long submit(SynthesisRequest request);
    // The outcome of the newest submitted request once it has finished (then cleared).
    std::optional<SynthesisOutcome> take_result();
    // Blocks until the newest request has finished and returns its outcome (an error when
    // nothing was submitted or the outcome was already taken).
    SynthesisOutcome wait();
    // True while a request is queued or running.
    bool busy() const;
    // How far the running request has come, 0 .. 1 (0 when idle).
    double progress() const;
    // Seconds the running request has been running (0 when idle): the panel shows its progress
    // only for runs longer than a glance.
    double running_seconds() const;
    // Drops the queued request and cancels the running one; neither hands back a result.
    void cancel();

private:
    void run();

    mutable std::mutex m_mutex;
    std::condition_variable m_changed;
    std::optional<SynthesisRequest> m_pending;
    unsigned long long m_pending_id = 0;
    unsigned long long m_running_id = 0;  // 0 when idle
    unsigned long long m_last_id = 0;
    unsigned long long m_taken_id = 0;  // the newest outcome handed out
    std::chrono::steady_clock::time_point m_running_since;
    std::shared_ptr<RunControl> m_running_control;  // of the running request; null when idle
    std::optional<SynthesisOutcome> m_done;
    bool m_stop = false;
    std::thread m_worker;  // last: starts after every member above exists
};

}  // namespace motex::app
