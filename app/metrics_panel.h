#pragma once
// The metrics tab: the engine's quality metrics (core/analysis/metrics.h) of the clip the
// preview is synthesized from and of the preview, side by side. They are computed on a worker
// thread when the input or the preview changes, never per frame; the tab shows the last
// finished pair meanwhile.
#include <future>
#include <memory>
#include <optional>
#include <tuple>

#include "app/document.h"
#include "app/model/editor.h"
#include "core/analysis/metrics.h"
#include "core/synth/method_output.h"

namespace motex::app {

struct MetricsPair {
    std::optional<MotionMetrics> input;
    std::optional<MotionMetrics> output;  // against the input (coverage, seam jerk)
};

class MetricsPanel {
public:
    // The preview changed (null: none); `generation` counts previews so a new one is seen.
    void set_preview(const Document* preview, std::shared_ptr<const MethodOutput> output,
                     unsigned long long generation);
    // Starts a computation when the input (current clip and trim) or the preview changed and
    // none is running; takes a finished one. `wait` blocks until it is done (headless runs).
    void update(const Editor& editor, bool wait);
    void gui();
    bool busy() const { return m_pending.valid(); }
    const MetricsPair& shown() const { return m_shown; }

private:
    using Key = std::tuple<const Motion*, int, int, unsigned long long>;

    const Document* m_preview = nullptr;
    std::shared_ptr<const MethodOutput> m_output;
    unsigned long long m_generation = 0;
    std::optional<Key> m_computed;  // what m_shown (or the pending run) is for
    std::future<MetricsPair> m_pending;
    MetricsPair m_shown;
};

}  // namespace motex::app
