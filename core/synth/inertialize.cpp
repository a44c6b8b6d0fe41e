#include "core/synth/inertialize.h"

#include <algorithm>

namespace motex {

OffsetDecay::OffsetDecay(const OffsetStart& s, int frames) {
    const double x0 = s.value;
    const double v0 = x0 * s.velocity > 0.0 ? 0.0 : s.velocity;  // away from zero: dropped
    double t = std::max(frames, 0);
    if (x0 * v0 < 0.0) t = std::min(t, -5.0 * x0 / v0);  // towards zero: no overshoot
    if (!(t > 1e-9) || x0 == 0.0) return;
    m_end = t;
    // Bollo's start acceleration: the one that keeps the quintic from overshooting zero.
    const double a0 = (-8.0 * v0 * t - 20.0 * x0) / (t * t);
    const double t2 = t * t, t3 = t2 * t;
    m_c = {x0,
           v0,
           a0 / 2.0,
           -(20.0 * x0 + 12.0 * v0 * t + 3.0 * a0 * t2) / (2.0 * t3),
           (30.0 * x0 + 16.0 * v0 * t + 3.0 * a0 * t2) / (2.0 * t3 * t),
           -(12.0 * x0 + 6.0 * v0 * t + a0 * t2) / (2.0 * t3 * t2)};
}

double OffsetDecay::value(double k) const {
    if (k >= m_end) return 0.0;
    return m_c[0] + k * (m_c[1] + k * (m_c[2] + k * (m_c[3] + k * (m_c[4] + k * m_c[5]))));
}

double OffsetDecay::velocity(double k) const {
    if (k >= m_end) return 0.0;
    return m_c[1] + k * (2.0 * m_c[2] + k * (3.0 * m_c[3] + k * (4.0 * m_c[4] + k * 5.0 * m_c[5])));
}

double OffsetDecay::acceleration(double k) const {
    if (k >= m_end) return 0.0;
    return 2.0 * m_c[2] + k * (6.0 * m_c[3] + k * (12.0 * m_c[4] + k * 20.0 * m_c[5]));
}

OffsetStart continue_gap(const std::array<double, 3>& gap, int known) {
    // Backward differences at frame -1 of the points at -1, -2, -3, then Newton's form at 0.
    if (known <= 0) return {};
    if (known == 1) return {gap[0], 0.0};
    const double first = gap[0] - gap[1];
    if (known == 2) return {gap[0] + first, first};
    const double second = gap[0] - 2.0 * gap[1] + gap[2];
    return {gap[0] + first + second, first + 1.5 * second};
}

}  // namespace motex
