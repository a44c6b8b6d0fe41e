#pragma once
// Dynamic resolution: picks the render scale of the moving 3D view from the measured times of
// the frames drawn at it, so a frame stays within its budget (no GL; pure logic, header-only
// so tests can drive it with made-up frame times).
#include <array>
#include <cmath>
#include <cstddef>

namespace motex::render {

class ResolutionController {
public:
    // The scales it steps through, smallest first; it starts at full scale.
    static constexpr std::array<float, 5> kScales = {0.5f, 0.625f, 0.75f, 0.875f, 1.0f};

    explicit ResolutionController(double budget_ms = 1000.0 / 60.0) : m_budget_ms(budget_ms) {}

    // Takes the wall time of one frame that drew the view at scale(). After a few frames at a
    // scale it steps down while the frames run over budget, and up only when the larger scale
    // (its pixel cost grows with the square of the scale) is predicted to fit with a margin:
    // the hysteresis that keeps it from flickering between two scales.
    void add_frame(double milliseconds) {
        if (!std::isfinite(milliseconds) || milliseconds < 0.0) return;
        // A short moving average: one slow frame (a page fault, another process) does not step.
        m_average_ms = m_frames_at_level == 0 ? milliseconds : 0.7 * m_average_ms + 0.3 * milliseconds;
        if (++m_frames_at_level < kSettleFrames) return;
        if (m_average_ms > 1.1 * m_budget_ms && m_level > 0) return step(-1);
        if (m_level + 1 < int(kScales.size())) {
            const double growth = double(kScales[size_t(m_level + 1)]) / double(kScales[size_t(m_level)]);
            if (m_average_ms * growth * growth < 0.85 * m_budget_ms) step(+1);
        }
    }
    float scale() const { return kScales[size_t(m_level)]; }
    double average_ms() const { return m_average_ms; }

private:
    void step(int direction) {
        m_level += direction;
        m_frames_at_level = 0;
    }

    static constexpr int kSettleFrames = 4;  // frames at a new scale before it is judged
    double m_budget_ms;
    int m_level = int(kScales.size()) - 1;
    int m_frames_at_level = 0;
    double m_average_ms = 0.0;
};

}  // namespace motex::render
