#include "core/math.h"

#include <cctype>
#include <cmath>

namespace motex {

std::string RotationOrder::name() const { return {axis_letter(axes[0]), axis_letter(axes[1]), axis_letter(axes[2])}; }

bool RotationOrder::parse(const std::string& text, RotationOrder& out) {
    if (text.size() != 3) return false;
    bool seen[3] = {false, false, false};
    RotationOrder order;
    for (int i = 0; i < 3; ++i) {
        const char c = static_cast<char>(std::toupper(static_cast<unsigned char>(text[i])));
        if (c < 'X' || c > 'Z' || seen[c - 'X']) return false;
        seen[c - 'X'] = true;
        order.axes[i] = static_cast<Axis>(c - 'X');
    }
    out = order;
    return true;
}

Quat euler_to_quat(const RotationOrder& order, const Vec3& angles_deg) {
    Quat q(1.0, 0.0, 0.0, 0.0);
    for (int i = 0; i < 3; ++i) q = q * glm::angleAxis(radians(angles_deg[i]), axis_vector(order.axes[i]));
    return q;
}

double unwrap_degrees(double angle, double reference) {
    return angle - 360.0 * std::round((angle - reference) / 360.0);
}

namespace {

double squared_distance(const Vec3& a, const Vec3& b) {
    const Vec3 d = a - b;
    return glm::dot(d, d);
}

Vec3 unwrap_towards(const Vec3& angles, const Vec3& hint) {
    return {unwrap_degrees(angles.x, hint.x), unwrap_degrees(angles.y, hint.y), unwrap_degrees(angles.z, hint.z)};
}

}  // namespace

Vec3 quat_to_euler(const RotationOrder& order, const Quat& q, const Vec3& hint_deg) {
    // R = Ri(a) Rj(b) Rk(c) with (i, j, k) a permutation; s is its parity. Then
    // sin b = s R[i][k], a = atan2(-s R[j][k], R[k][k]), c = atan2(-s R[i][j], R[i][i]).
    const glm::dmat3 m = glm::mat3_cast(glm::normalize(q));
    auto r = [&m](int row, int col) { return m[col][row]; };  // glm is column-major
    const int i = static_cast<int>(order.axes[0]);
    const int j = static_cast<int>(order.axes[1]);
    const int k = static_cast<int>(order.axes[2]);
    const double s = ((j - i + 3) % 3 == 1) ? 1.0 : -1.0;

    const double cos_b = std::hypot(r(i, i), r(i, j));
    const double b = std::atan2(s * r(i, k), cos_b);
    double a = 0.0;
    double c = 0.0;
    if (cos_b > 1e-12) {
        a = std::atan2(-s * r(j, k), r(k, k));
        c = std::atan2(-s * r(i, j), r(i, i));
    } else {
        // Gimbal lock: only a +- c is determined. Keep c at the hint and solve for a
        // from the remaining rotation Ri(a) = q Rk(c)^-1 Rj(b)^-1, a twist about axis i.
        c = radians(hint_deg.z);
        const Quat qa = q * glm::conjugate(glm::angleAxis(c, axis_vector(order.axes[2]))) *
                        glm::conjugate(glm::angleAxis(b, axis_vector(order.axes[1])));
        const Vec3 ai = axis_vector(order.axes[0]);
        a = 2.0 * std::atan2(glm::dot(Vec3(qa.x, qa.y, qa.z), ai), qa.w);
    }
    const Vec3 first = unwrap_towards(Vec3(degrees(a), degrees(b), degrees(c)), hint_deg);
    const Vec3 second = unwrap_towards(Vec3(degrees(a) + 180.0, 180.0 - degrees(b), degrees(c) + 180.0), hint_deg);
    return squared_distance(first, hint_deg) <= squared_distance(second, hint_deg) ? first : second;
}

}  // namespace motex
