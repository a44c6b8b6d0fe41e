#include "core/ik.h"

#include <algorithm>
#include <cmath>

namespace motex {

namespace {

constexpr double kTiny = 1e-12;

Vec3 any_perpendicular(const Vec3& v) {
    const Vec3 other = std::abs(v.x) < 0.9 * glm::length(v) ? Vec3(1.0, 0.0, 0.0) : Vec3(0.0, 1.0, 0.0);
    return glm::normalize(glm::cross(v, other));
}

double wrap_pi(double a) { return a - 2.0 * kPi * std::round(a / (2.0 * kPi)); }

}  // namespace

Quat rotation_between(const Vec3& from, const Vec3& to) {
    const double lf = glm::length(from), lt = glm::length(to);
    if (lf < kTiny || lt < kTiny) return Quat(1.0, 0.0, 0.0, 0.0);
    const Vec3 f = from / lf, t = to / lt;
    const double c = glm::dot(f, t);
    if (c < -1.0 + 1e-12) return glm::angleAxis(kPi, any_perpendicular(f));
    // Half-way quaternion: (1 + c, f x t) normalized, exact for every other angle.
    const Vec3 axis = glm::cross(f, t);
    return glm::normalize(Quat(1.0 + c, axis.x, axis.y, axis.z));
}

TwoBoneSolution solve_two_bone_ik(const Vec3& hip, const Vec3& knee, const Vec3& ankle, const Vec3& target,
                                  const Vec3& hinge_axis) {
    TwoBoneSolution out;
    const Vec3 a = knee - hip, b = ankle - knee;
    const Vec3 n = glm::length(hinge_axis) > kTiny ? glm::normalize(hinge_axis) : any_perpendicular(a);
    // |a + R(d) b|^2 = |a|^2 + |b|^2 + 2 (a.b_par + C cos d + S sin d) with b_par along n.
    const Vec3 b_par = glm::dot(b, n) * n, b_perp = b - b_par;
    const double cos_term = glm::dot(a, b_perp), sin_term = glm::dot(a, glm::cross(n, b_perp));
    const double amplitude = std::hypot(cos_term, sin_term);
    const double reach = glm::length(target - hip);
    const double wanted = 0.5 * (reach * reach - glm::dot(a, a) - glm::dot(b, b)) - glm::dot(a, b_par);
    double bend = 0.0;
    if (amplitude > kTiny) {
        const double ratio = wanted / amplitude;
        out.reached = std::abs(ratio) <= 1.0 + 1e-9;
        const double phase = std::atan2(sin_term, cos_term);
        const double spread = std::acos(std::clamp(ratio, -1.0, 1.0));
        const double first = wrap_pi(phase + spread), second = wrap_pi(phase - spread);
        bend = std::abs(first) <= std::abs(second) ? first : second;
    } else {
        out.reached = std::abs(wanted) < 1e-9 * (1.0 + glm::dot(a, a) + glm::dot(b, b));
    }
    out.bend = bend;
    const Vec3 bent_ankle = a + glm::angleAxis(bend, n) * b;
    out.swing = rotation_between(bent_ankle, target - hip);
    return out;
}

double two_bone_max_reach(const Vec3& hip, const Vec3& knee, const Vec3& ankle, const Vec3& hinge_axis) {
    const Vec3 a = knee - hip, b = ankle - knee;
    const Vec3 n = glm::length(hinge_axis) > kTiny ? glm::normalize(hinge_axis) : any_perpendicular(a);
    const Vec3 b_par = glm::dot(b, n) * n, b_perp = b - b_par;
    const double amplitude = glm::length(a - glm::dot(a, n) * n) * glm::length(b_perp);
    return std::sqrt(std::max(0.0, glm::dot(a, a) + glm::dot(b, b) + 2.0 * (glm::dot(a, b_par) + amplitude)));
}

}  // namespace motex
