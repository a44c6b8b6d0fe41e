#include <catch2/catch.hpp>

#include "core/math.h"

using namespace motex;

namespace {
double rotation_difference(const Quat& a, const Quat& b) {
    return 1.0 - std::abs(glm::dot(glm::normalize(a), glm::normalize(b)));
}
}  // namespace

TEST_CASE("rotation orders parse only permutations of XYZ", "[math]") {
    RotationOrder order;
    CHECK(RotationOrder::parse("zxy", order));
    CHECK(order.name() == "ZXY");
    CHECK_FALSE(RotationOrder::parse("XXY", order));
    CHECK_FALSE(RotationOrder::parse("XY", order));
    CHECK_FALSE(RotationOrder::parse("XYW", order));
}

TEST_CASE("euler_to_quat composes left to right as BVH reads channels", "[math]") {
    const RotationOrder zyx{{Axis::Z, Axis::Y, Axis::X}};
    const Quat q = euler_to_quat(zyx, Vec3(90.0, 0.0, 90.0));
    // Rz(90) * Rx(90) applied to +Y: Rx(90) takes +Y to +Z, Rz(90) keeps +Z.
    const Vec3 v = q * Vec3(0.0, 1.0, 0.0);
    CHECK(v.x == Approx(0.0).margin(1e-12));
    CHECK(v.y == Approx(0.0).margin(1e-12));
    CHECK(v.z == Approx(1.0));
}

TEST_CASE("quat_to_euler inverts euler_to_quat in every order", "[math]") {
    const char* orders[] = {"XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX"};
    const Vec3 samples[] = {{10.0, 20.0, 30.0}, {-170.0, 80.0, 5.0}, {45.0, -89.0, 120.0}, {0.0, 0.0, 0.0}};
    for (const char* name : orders) {
        RotationOrder order;
        REQUIRE(RotationOrder::parse(name, order));
        for (const Vec3& angles : samples) {
            const Quat q = euler_to_quat(order, angles);
            const Vec3 back = quat_to_euler(order, q, angles);
            INFO(name << " " << angles.x << " " << angles.y << " " << angles.z);
            CHECK(back.x == Approx(angles.x).margin(1e-7));
            CHECK(back.y == Approx(angles.y).margin(1e-7));
            CHECK(back.z == Approx(angles.z).margin(1e-7));
        }
    }
}

TEST_CASE("quat_to_euler follows the hint across +-180", "[math]") {
    const RotationOrder zxy{{Axis::Z, Axis::X, Axis::Y}};
    const Vec3 angles(190.0, 10.0, -200.0);
    const Vec3 back = quat_to_euler(zxy, euler_to_quat(zxy, angles), Vec3(185.0, 12.0, -195.0));
    CHECK(back.x == Approx(190.0));
    CHECK(back.y == Approx(10.0));
    CHECK(back.z == Approx(-200.0));
}

TEST_CASE("quat_to_euler at gimbal lock still reproduces the rotation", "[math]") {
    const RotationOrder xyz{{Axis::X, Axis::Y, Axis::Z}};
    const Quat q = euler_to_quat(xyz, Vec3(30.0, 90.0, 20.0));
    const Vec3 back = quat_to_euler(xyz, q, Vec3(0.0, 90.0, 20.0));
    CHECK(rotation_difference(euler_to_quat(xyz, back), q) < 1e-12);
    CHECK(back.z == Approx(20.0));
}

TEST_CASE("unwrap_degrees brings an angle within 180 of the reference", "[math]") {
    CHECK(unwrap_degrees(-179.0, 179.0) == Approx(181.0));
    CHECK(unwrap_degrees(720.0 + 5.0, 0.0) == Approx(5.0));
    CHECK(unwrap_degrees(-90.0, 0.0) == Approx(-90.0));
}
