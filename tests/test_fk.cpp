// Forward kinematics on a hand-built hierarchy with numbers worked out by hand.
#include <catch2/catch.hpp>

#include "core/fk.h"

using namespace motex;

namespace {

// Root at the origin with 6 channels, a child 10 units up, a grandchild 5 units along +X.
Skeleton three_joint_chain() {
    Skeleton s;
    Joint root;
    root.name = "root";
    root.channels = {ChannelType::Xposition, ChannelType::Yposition, ChannelType::Zposition,
                     ChannelType::Zrotation, ChannelType::Xrotation, ChannelType::Yrotation};
    root.rotation_order = {{Axis::Z, Axis::X, Axis::Y}};
    Joint spine;
    spine.name = "spine";
    spine.parent = 0;
    spine.offset = Vec3(0.0, 10.0, 0.0);
    spine.channels = {ChannelType::Zrotation, ChannelType::Yrotation, ChannelType::Xrotation};
    spine.rotation_order = {{Axis::Z, Axis::Y, Axis::X}};
    Joint tip;
    tip.name = "spine_end";
    tip.parent = 1;
    tip.offset = Vec3(5.0, 0.0, 0.0);
    tip.is_end_site = true;
    s.joints = {root, spine, tip};
    s.assign_columns();
    return s;
}

}  // namespace

TEST_CASE("a hand-built skeleton validates and lays out its columns", "[fk]") {
    Skeleton s = three_joint_chain();
    CHECK(s.validate().ok());
    CHECK(s.channel_count() == 9);
    CHECK(s.joints[1].first_column == 6);
    CHECK(s.animated_joint_count() == 2);
    CHECK(s.find("spine_end") == 2);
    CHECK_FALSE(s.find("nope").has_value());

    s.joints[2].parent = 2;
    CHECK_FALSE(s.validate().ok());
    s = three_joint_chain();
    s.joints[2].name = "spine";
    CHECK(s.validate().error().message.find("twice") != std::string::npos);
}

TEST_CASE("world positions follow rotations down the chain", "[fk]") {
    const Skeleton s = three_joint_chain();
    std::vector<JointTransform> world(3);

    SECTION("rest pose is the sum of offsets, shifted by the root's position channels") {
        const double frame[9] = {1.0, 2.0, 3.0, 0, 0, 0, 0, 0, 0};
        world_transforms(s, frame, world);
        CHECK(world[2].position.x == Approx(6.0));
        CHECK(world[2].position.y == Approx(12.0));
        CHECK(world[2].position.z == Approx(3.0));
    }
    SECTION("a 90 degree root yaw turns the tip from +X to -Z") {
        const double frame[9] = {0, 0, 0, 0.0, 0.0, 90.0, 0, 0, 0};  // Yrotation = 90
        world_transforms(s, frame, world);
        CHECK(world[2].position.x == Approx(0.0).margin(1e-12));
        CHECK(world[2].position.y == Approx(10.0));
        CHECK(world[2].position.z == Approx(-5.0));
    }
    SECTION("the spine's Z then X rotation: Rz(90) Rx(90) applied to (5,0,0)") {
        // Rx(90) keeps +X; Rz(90) takes +X to +Y: the tip sits 5 above the spine.
        const double frame[9] = {0, 0, 0, 0, 0, 0, 90.0, 0.0, 90.0};
        world_transforms(s, frame, world);
        CHECK(world[2].position.x == Approx(0.0).margin(1e-12));
        CHECK(world[2].position.y == Approx(15.0));
        CHECK(world[2].position.z == Approx(0.0).margin(1e-12));
    }
    SECTION("the root's Z-X-Y order differs from X-Y-Z: Rz(90) Rx(90) Ry(0) on the spine offset") {
        // Rx(90) takes (0,10,0) to (0,0,10); Rz(90) keeps it: spine at (0,0,10).
        const double frame[9] = {0, 0, 0, 90.0, 90.0, 0.0, 0, 0, 0};
        world_transforms(s, frame, world);
        CHECK(world[1].position.x == Approx(0.0).margin(1e-12));
        CHECK(world[1].position.y == Approx(0.0).margin(1e-12));
        CHECK(world[1].position.z == Approx(10.0));
    }
}

TEST_CASE("an ASF-style axis conjugates the joint rotation", "[fk]") {
    Skeleton s = three_joint_chain();
    // Axis rotating +X onto +Z: a rotation about the joint's local X is then about world Z.
    s.joints[1].axis = glm::angleAxis(radians(-90.0), Vec3(0.0, 1.0, 0.0));
    std::vector<JointTransform> world(3);
    const double frame[9] = {0, 0, 0, 0, 0, 0, 0.0, 0.0, 90.0};  // spine Xrotation 90
    world_transforms(s, frame, world);
    // Rotation of 90 about axis*X = (0,0,1) takes the tip offset (5,0,0) to (0,5,0).
    CHECK(world[2].position.x == Approx(0.0).margin(1e-12));
    CHECK(world[2].position.y == Approx(15.0));
}

TEST_CASE("unwrap_angles removes 360 degree jumps from rotation columns only", "[fk][motion]") {
    Motion m;
    m.skeleton = three_joint_chain();
    m.frames = FrameImage::Zero(3, 9);
    m.frames(0, 3) = 179.0;
    m.frames(1, 3) = -179.0;
    m.frames(2, 3) = -170.0;
    m.frames(1, 0) = 400.0;  // a position: left alone
    m.unwrap_angles();
    CHECK(m.frames(1, 3) == Approx(181.0));
    CHECK(m.frames(2, 3) == Approx(190.0));
    CHECK(m.frames(1, 0) == Approx(400.0));
    CHECK(m.validate().ok());
    CHECK(m.column_name(7) == "spine.Yrotation");
    CHECK(m.column_of(1, ChannelType::Xrotation) == 8);
    CHECK(m.column_of(2, ChannelType::Xrotation) == -1);
}

TEST_CASE("unit detection picks the unit in which the skeleton is human-sized", "[motion]") {
    Skeleton s;
    Joint root;
    root.name = "hips";
    Joint head;
    head.name = "head";
    head.parent = 0;
    Joint foot;
    foot.name = "foot";
    foot.parent = 0;
    s.joints = {root, head, foot};
    s.assign_columns();
    auto with_height = [&](double h) {
        s.joints[1].offset = Vec3(0.0, 0.45 * h, 0.0);
        s.joints[2].offset = Vec3(0.0, -0.55 * h, 0.0);
        return detect_unit(s, UpAxis::Y);
    };
    CHECK(with_height(1.8).name == "m");
    CHECK(with_height(165.0).name == "cm");
    CHECK(with_height(68.0).name == "in");
    CHECK(with_height(30.0).name == "cmu");
    CHECK(with_height(30.0).detected);
    CHECK(with_height(30.0).metres_per_unit == Approx(0.0254 / 0.45));
}
