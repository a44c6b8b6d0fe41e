#pragma once
// Dynamic resolution: picks how the moving 3D view renders (its scale and whether it is
// multisampled) from the measured times of the frames drawn that way, so a frame stays within
// its budget (no GL; pure logic, header-only so tests can drive it with made-up frame times).
#include <array>
#include <cmath>
#include <compare>
#include <cstddef>

namespace motex::render {

struct RenderQuality {
    float scale = 1.0f;        // of the view's size in each direction
    bool multisampled = true;  // with the view's MSAA samples, else one sample
    auto operator<=>(const RenderQuality&) const = default;
    bool full() const { return scale == 1.0f && multisampled; }
};

class ResolutionController {
public:
    // The levels it steps through, cheapest first; it starts at the last, full quality. The
    // samples go last: under llvmpipe 4x MSAA costs about twice the pixels of one sample, and
    // a half-scale picture stretched over the view with a linear filter hides the steps of
    // its edges better than a sharp aliased one would.
    static constexpr std::array<RenderQuality, 6> kLevels = {{
        {0.5f, false},
        {0.5f, true},
        {0.625f, true},
        {0.75f, true},
        {0.875f, true},
        {1.0f, true},
    }};
    static constexpr double kMultisampleCost = 2.0;  // of a multisampled pixel, against one sample

    // The pixel cost of a level against full scale with one sample.
    static double relative_cost(const RenderQuality& q) {
        return double(q.scale) * double(q.scale) * (q.multisampled ? kMultisampleCost : 1.0);
    }

    explicit ResolutionController(double budget_ms = 1000.0 / 60.0) : m_budget_ms(budget_ms) {}

    // Takes the wall time of one frame that drew the view at quality(). After a few frames at
    // a level it goes down while the frames run over budget, and up one level only when the
    // next (all of its time taken as growing with its pixel cost) is predicted to fit with a
    // margin: the hysteresis that keeps it from flickering between two levels. Going down it
    // jumps to the finest level predicted to fit the same way; that prediction is optimistic
    // (not all of a frame shrinks with its pixels), so it never jumps past the level needed and
    // a view that starts at full quality on a slow renderer gets there in a few steps.
    void add_frame(double milliseconds) {
        if (!std::isfinite(milliseconds) || milliseconds < 0.0) return;
        // A short moving average: one slow frame (a page fault, another process) does not step.
        m_average_ms = m_frames_at_level == 0 ? milliseconds : 0.7 * m_average_ms + 0.3 * milliseconds;
        if (++m_frames_at_level < kSettleFrames) return;
        if (m_average_ms > 1.1 * m_budget_ms && m_level > 0) return go_to(finest_level_fitting());
        if (m_level + 1 < int(kLevels.size()) && predicted_ms(m_level + 1) < 0.85 * m_budget_ms) go_to(m_level + 1);
    }
    RenderQuality quality() const { return kLevels[size_t(m_level)]; }
    float scale() const { return quality().scale; }
    double average_ms() const { return m_average_ms; }

private:
    double predicted_ms(int level) const {
        return m_average_ms * relative_cost(kLevels[size_t(level)]) / relative_cost(quality());
    }
    // Below the current level (the coarsest when none is predicted to fit the budget).
    int finest_level_fitting() const {
        int level = m_level - 1;
        while (level > 0 && predicted_ms(level) > m_budget_ms) --level;
        return level;
    }
    void go_to(int level) {
        m_level = level;
        m_frames_at_level = 0;
    }

    static constexpr int kSettleFrames = 4;  // frames at a new level before it is judged
    double m_budget_ms;
    int m_level = int(kLevels.size()) - 1;
    int m_frames_at_level = 0;
    double m_average_ms = 0.0;
};

}  // namespace motex::render
