#include "app/model/synthesis_job.h"

#include <chrono>

namespace motex::app {

SynthesisJob::SynthesisJob() : m_worker([this] { run(); }) {}

SynthesisJob::~SynthesisJob() {
    {
        std::lock_guard lock(m_mutex);
        m_stop = true;
        m_pending.reset();
        if (m_running_control) m_running_control->cancel();
    }
    m_changed.notify_all();
    m_worker.join();
}

unsigned long long SynthesisJob::submit(SynthesisRequest request) {
    std::lock_guard lock(m_mutex);
    m_pending = std::move(request);
    m_pending_id = ++m_last_id;
    m_done.reset();
    if (m_running_control) m_running_control->cancel();
    m_changed.notify_all();
    return m_pending_id;
}

std::optional<SynthesisOutcome> SynthesisJob::take_result() {
    std::lock_guard lock(m_mutex);
    std::optional<SynthesisOutcome> out = std::move(m_done);
    m_done.reset();
    if (out) m_taken_id = out->id;
    return out;
}

SynthesisOutcome SynthesisJob::wait() {
    std::unique_lock lock(m_mutex);
    m_changed.wait(lock, [this] { return m_done.has_value() || m_taken_id == m_last_id; });
    if (!m_done) return SynthesisOutcome{m_last_id, Error{"", 0, 0, "no synthesis result is waiting"}, 0.0};
    SynthesisOutcome out = std::move(*m_done);
    m_done.reset();
    m_taken_id = out.id;
    return out;
}

bool SynthesisJob::busy() const {
    std::lock_guard lock(m_mutex);
    return m_pending.has_value() || m_running_id != 0;
}

double SynthesisJob::progress() const {
    std::lock_guard lock(m_mutex);
    return m_running_control ? m_running_control->progress() : 0.0;
}

double SynthesisJob::running_seconds() const {
    std::lock_guard lock(m_mutex);
    if (!m_running_control) return 0.0;
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - m_running_since).count();
}

void SynthesisJob::cancel() {
    {
        std::lock_guard lock(m_mutex);
        m_pending.reset();
        m_done.reset();
        if (m_running_control) m_running_control->cancel();
        m_taken_id = m_last_id;  // nothing of these requests will be handed out: wait() returns
    }
    m_changed.notify_all();
}

void SynthesisJob::run() {
    std::unique_lock lock(m_mutex);
    for (;;) {
        m_changed.wait(lock, [this] { return m_stop || m_pending.has_value(); });
        if (m_stop) return;
        SynthesisRequest request = std::move(*m_pending);
        m_pending.reset();
        m_running_id = m_pending_id;
        auto control = std::make_shared<RunControl>();
        m_running_control = control;
        m_running_since = std::chrono::steady_clock::now();
        lock.unlock();

        std::vector<Motion> clips;
        clips.reserve(request.clips.size());
        for (const std::shared_ptr<const Motion>& clip : request.clips) clips.push_back(*clip);
        const auto start = std::chrono::steady_clock::now();
        Result<SynthesisResult> result = synthesize(clips, request.settings, control.get());
        const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

        lock.lock();
        // A newer request supersedes this one: its result is never shown.
        if (m_running_id == m_last_id && !control->cancelled())
            m_done = SynthesisOutcome{m_running_id, std::move(result), seconds};
        m_running_id = 0;
        m_running_control.reset();
        m_changed.notify_all();
    }
}

}  // namespace motex::app
