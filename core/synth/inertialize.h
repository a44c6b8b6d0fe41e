#pragma once
// Inertialization (Bollo, "Inertialization: High-Performance Animation Transitions in Gears of
// War", GDC 2018): when a signal switches to a new source, the gap between the continuation of
// what it showed and the new source is carried as an offset that decays to zero, so the signal
// does not jump. The offset is Bollo's quintic: it starts at the gap with the gap's velocity and
// reaches zero with zero velocity and acceleration at the end of the window, so it adds no jump
// there either. As in Bollo's, the start velocity is kept when it heads towards zero (the
// window then shortens so the offset does not overshoot) and set to zero when it heads away:
// the offset never grows beyond the gap, and a signal switching every frame cannot build one
// up (keeping that velocity too swung an ASF walk's joints, 7.7x its jerk). Time is in frames.
// The per-sample search (core/synth/sample_search.h) uses it per channel.
#include <array>

namespace motex {

// The offset where it starts: value and velocity (per frame).
struct OffsetStart {
    double value = 0.0, velocity = 0.0;
};

class OffsetDecay {
public:
    OffsetDecay() = default;  // zero everywhere
    // An offset starting from `start` at frame 0 and zero from frame `frames` on (frames <= 0:
    // zero everywhere), sooner when its velocity heads towards zero fast.
    OffsetDecay(const OffsetStart& start, int frames);

    // At `frame` frames after the start; exactly 0 from the end of the window on.
    double value(double frame) const;
    double velocity(double frame) const;
    double acceleration(double frame) const;
    double end() const { return m_end; }  // the frame it reaches zero at (at most `frames`)

private:
    std::array<double, 6> m_c{};  // coefficients of frame^0 .. frame^5
    double m_end = 0.0;
};

// The start that continues a signal's past smoothly on a new source: `gap[i]` (i = 0, 1, 2)
// is what was written i + 1 frames before the switch minus the new source's own value then.
// The quadratic through the first `known` of them (0 to 3; fewer points, lower order; none:
// no offset) extrapolated to the switch frame gives the start's value and velocity.
OffsetStart continue_gap(const std::array<double, 3>& gap, int known);

}  // namespace motex
