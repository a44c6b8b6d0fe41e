#pragma once
// The one math layer (STYLE.md rule 5): GLM (double precision) for transforms and
// quaternions, Eigen for numerics. Conversions between the two live here.
#include <array>
#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>
#include <string>

#include "core/eigen.h"

namespace motex {

using Vec3 = glm::dvec3;
using Quat = glm::dquat;  // glm stores (w, x, y, z); construct with Quat(w, x, y, z)
using Mat4 = glm::dmat4;

constexpr double kPi = 3.14159265358979323846;
inline double radians(double deg) { return deg * (kPi / 180.0); }
inline double degrees(double rad) { return rad * (180.0 / kPi); }

enum class Axis : unsigned char { X = 0, Y = 1, Z = 2 };

inline Vec3 axis_vector(Axis a) {
    Vec3 v(0.0);
    v[static_cast<int>(a)] = 1.0;
    return v;
}
inline char axis_letter(Axis a) { return "XYZ"[static_cast<int>(a)]; }

// A Tait-Bryan rotation order as a matrix product, left to right: {Z, X, Y} means
// R = Rz(a0) * Rx(a1) * Ry(a2) for column vectors. This is BVH's reading of
// "Zrotation Xrotation Yrotation"; ASF's "rx ry rz" (applied x first) is {Z, Y, X}.
struct RotationOrder {
    std::array<Axis, 3> axes{Axis::Z, Axis::Y, Axis::X};

    bool operator==(const RotationOrder&) const = default;
    std::string name() const;  // "ZYX"
    // Parses "ZYX" / "zyx"; returns false unless it is a permutation of X, Y, Z.
    static bool parse(const std::string& text, RotationOrder& out);
};

// Angles in degrees, one per axis of `order`, in the order's sequence.
Quat euler_to_quat(const RotationOrder& order, const Vec3& angles_deg);

// The Euler angles (degrees) of q in `order`. Of the two solutions and all their
// 360-degree shifts, returns the one nearest `hint_deg`, so a sequence of frames stays
// continuous (no wrap at +-180) when each frame passes the previous frame's angles.
Vec3 quat_to_euler(const RotationOrder& order, const Quat& q, const Vec3& hint_deg = Vec3(0.0));

// Shifts `angle` by multiples of 360 to lie within 180 of `reference`.
double unwrap_degrees(double angle, double reference);

inline Eigen::Vector3d to_eigen(const Vec3& v) { return {v.x, v.y, v.z}; }
inline Vec3 to_glm(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

}  // namespace motex
