// The non-GL part of the viewport's overlays (app/model/viewport_overlays.h): footprints from
// the engine's contacts, stride marks placed on the walker's path, default trail joints and
// the trail's time window, on CMU 07_05 and on hand-made motions.
#include <catch2/catch.hpp>
#include <cmath>

#include "app/model/viewport_overlays.h"
#include "core/analysis/contacts.h"
#include "core/io/motion_file.h"
#include "core/root_motion.h"
#include "support.h"

using namespace motex;
using namespace motex::app;

namespace {

Motion load_07_05() {
    LoadOptions options;
    options.drop_synthetic_rest_frame = true;  // as the app shows it: 517 frames
    Result<Motion> motion = load_motion(test::mocap("cmu-bvh/motion-viewer/07_05.bvh"), options);
    REQUIRE(motion);
    return std::move(*motion);
}

// A one-joint motion with no feet, standing still (or moving along +X at `speed` units/frame).
Motion single_joint(int frames, double speed) {
    Motion motion;
    Joint root;
    root.name = "Hips";
    root.channels = {ChannelType::Xposition, ChannelType::Yposition, ChannelType::Zposition};
    motion.skeleton.joints.push_back(root);
    motion.skeleton.assign_columns();
    motion.fps = 30.0;
    motion.frames = FrameImage::Zero(frames, 3);
    for (int t = 0; t < frames; ++t) motion.frames(t, 0) = speed * t;
    return motion;
}

Vec3 horizontal(const Vec3& v) { return {v.x, 0.0, v.z}; }

}  // namespace

TEST_CASE("footprints of CMU 07_05 are the engine's contacts, placed under the foot", "[overlays]") {
    const Motion motion = load_07_05();
    REQUIRE(motion.frame_count() == 517);
    const PoseTrack poses = forward_kinematics(motion);
    const std::vector<Footprint> prints = find_footprints(motion, poses);
    const Result<Feet> feet = find_feet(motion.skeleton);
    REQUIRE(feet);
    const FootContacts contacts = detect_contacts(motion, poses, *feet);

    std::vector<int> left_starts, right_starts;
    for (const Footprint& p : prints) (p.side == FootSide::Left ? left_starts : right_starts).push_back(p.first);
    // A contact under way at frame 0 is a footprint, but not a touchdown.
    const auto touchdowns_or_start = [](const std::vector<bool>& contact) {
        std::vector<int> starts = touchdowns(contact);
        if (!contact.empty() && contact.front()) starts.insert(starts.begin(), 0);
        return starts;
    };
    CHECK(left_starts == touchdowns_or_start(contacts.left));
    CHECK(right_starts == touchdowns_or_start(contacts.right));
    CHECK(right_starts == std::vector<int>{0, 135, 322, 507});  // the right foot's touchdowns, as motex-cli analyze
    // A 4.3 s slow walk: a few steps of each foot.
    CHECK(left_starts.size() >= 3);
    CHECK(right_starts.size() >= 3);

    const double m = motion.unit.metres_per_unit;
    for (size_t i = 0; i < prints.size(); ++i) {
        const Footprint& p = prints[i];
        INFO("footprint " << i << " frames " << p.first << ".." << p.last);
        const FootJoints& foot = p.side == FootSide::Left ? feet->left : feet->right;
        for (int t = p.first; t <= p.last; ++t)
            CHECK((p.side == FootSide::Left ? contacts.left : contacts.right)[size_t(t)]);
        CHECK(p.position.y == 0.0);  // Y up: on the ground plane
        // Under the planted foot: within 12 cm of the ankle in the middle of the contact.
        const Vec3 ankle = poses.at((p.first + p.last) / 2, foot.ankle).position;
        CHECK(glm::length(horizontal(ankle) - p.position) * m < 0.12);
        CHECK(glm::length(p.toe_direction) == Approx(1.0).margin(1e-9));
    }
    // Each foot steps forward: consecutive prints of one foot are a stride apart (0.8-1.6 m for
    // a slow walk), and the toes point the way the walker goes.
    const int root = root_motion_joint(motion);
    const Vec3 travel = glm::normalize(horizontal(poses.at(516, root).position - poses.at(0, root).position));
    for (size_t i = 1; i < prints.size(); ++i) {
        if (prints[i].side != prints[i - 1].side) continue;
        const double stride = glm::length(prints[i].position - prints[i - 1].position) * m;
        INFO("stride ending at print " << i << ": " << stride << " m");
        CHECK(stride > 0.8);
        CHECK(stride < 1.6);
    }
    for (const Footprint& p : prints) CHECK(glm::dot(p.toe_direction, travel) > 0.7);

    // footprint_at finds the contact a frame is in, and none between contacts.
    const Footprint& first_left = prints.front();
    REQUIRE(first_left.side == FootSide::Left);
    CHECK(footprint_at(prints, FootSide::Left, first_left.first) == 0);
    CHECK(footprint_at(prints, FootSide::Left, first_left.last) == 0);
    CHECK(footprint_at(prints, FootSide::Left, first_left.last + 1) != 0);
    if (first_left.first > 0) CHECK(footprint_at(prints, FootSide::Left, first_left.first - 1) == -1);
}

TEST_CASE("stride marks of CMU 07_05 sit at the root's ground point facing the walk", "[overlays]") {
    const Motion motion = load_07_05();
    const PoseTrack poses = forward_kinematics(motion);
    const int root = root_motion_joint(motion);
    // The detected marks (motex-cli analyze: 135, 322, 507), one outside the clip and one negative.
    const std::vector<int> marks = {-4, 135, 322, 507, 517};
    const std::vector<StrideMarkPlace> places = place_stride_marks(motion, poses, marks);
    REQUIRE(places.size() == 3);
    const Vec3 travel = glm::normalize(horizontal(poses.at(516, root).position - poses.at(0, root).position));
    double previous_along = -1e9;
    for (size_t i = 0; i < places.size(); ++i) {
        INFO("mark at " << places[i].frame);
        CHECK(places[i].frame == marks[i + 1]);
        const Vec3 expected = horizontal(poses.at(places[i].frame, root).position);
        CHECK(glm::length(places[i].position - expected) < 1e-9);
        CHECK(glm::length(places[i].forward) == Approx(1.0).margin(1e-9));
        CHECK(glm::dot(places[i].forward, travel) > 0.9);
        // Marks follow one another along the walk, each a stride (0.8-1.6 m) on.
        const double along = glm::dot(places[i].position, travel) * motion.unit.metres_per_unit;
        if (i > 0) {
            CHECK(along - previous_along > 0.8);
            CHECK(along - previous_along < 1.6);
        }
        previous_along = along;
    }
    CHECK(stride_at(marks, 135) == 1);
    CHECK(stride_at(marks, 321) == 1);
    CHECK(stride_at(marks, 322) == 2);
    CHECK(stride_at(std::vector<int>{135, 322, 507}, 100) == -1);
    CHECK(stride_at(std::vector<int>{135, 322, 507}, 507) == -1);
    CHECK(stride_at(std::vector<int>{135}, 200) == -1);
}

TEST_CASE("default trail joints are the root and both toes", "[overlays]") {
    const Motion motion = load_07_05();
    const std::vector<int> joints = default_trail_joints(motion);
    REQUIRE(joints.size() == 3);
    CHECK(motion.skeleton.joints[size_t(joints[0])].name == "Hips");
    const Result<Feet> feet = find_feet(motion.skeleton);
    REQUIRE(feet);
    CHECK(joints[1] == feet->left.toe);
    CHECK(joints[2] == feet->right.toe);
}

TEST_CASE("a trail spans the last second and the next half second, fading away from now", "[overlays]") {
    // 120 fps: 120 frames back, 60 ahead, clamped to the clip.
    CHECK(trail_span(200, 517, 120.0).first == 80);
    CHECK(trail_span(200, 517, 120.0).last == 260);
    CHECK(trail_span(10, 517, 120.0).first == 0);
    CHECK(trail_span(500, 517, 120.0).last == 516);
    CHECK(trail_span(9999, 517, 120.0).last == 516);  // a frame past the end holds the last
    CHECK(trail_span(9999, 517, 120.0).first == 396);
    CHECK(trail_span(0, 0, 120.0).last < trail_span(0, 0, 120.0).first);  // no frames: empty

    CHECK(trail_fade(200, 200, 120.0) == Approx(1.0f));
    CHECK(trail_fade(140, 200, 120.0) == Approx(0.25f));  // half a second back: (1 - 0.5)^2
    CHECK(trail_fade(230, 200, 120.0) == Approx(0.25f));  // a quarter second ahead, half of 0.5 s
    CHECK(trail_fade(80, 200, 120.0) == 0.0f);
    CHECK(trail_fade(260, 200, 120.0) == 0.0f);
    CHECK(trail_fade(100, 200, 120.0) > trail_fade(90, 200, 120.0));
    // A nonsense frame rate is clamped, not divided by.
    CHECK(std::isfinite(trail_fade(3, 1, 0.0)));
    CHECK(trail_span(5, 10, -3.0).first >= 0);
}

TEST_CASE("overlays of motions without feet or frames are empty, never an error", "[overlays][invalid]") {
    SECTION("one joint and no feet: no footprints, the root is the only trail joint") {
        const Motion motion = single_joint(40, 1.0);
        const PoseTrack poses = forward_kinematics(motion);
        CHECK(find_footprints(motion, poses).empty());
        CHECK(default_trail_joints(motion) == std::vector<int>{0});
        // Moving along +X: the mark faces +X.
        const std::vector<StrideMarkPlace> places = place_stride_marks(motion, poses, std::vector<int>{20});
        REQUIRE(places.size() == 1);
        CHECK(places[0].position.x == Approx(20.0));
        CHECK(places[0].forward.x == Approx(1.0));
    }
    SECTION("standing still: a mark still has a direction (+X)") {
        const Motion motion = single_joint(10, 0.0);
        const PoseTrack poses = forward_kinematics(motion);
        const std::vector<StrideMarkPlace> places = place_stride_marks(motion, poses, std::vector<int>{0, 9});
        REQUIRE(places.size() == 2);
        CHECK(places[1].forward == Vec3(1.0, 0.0, 0.0));
    }
    SECTION("no frames at all") {
        const Motion motion = single_joint(0, 0.0);
        const PoseTrack poses;
        CHECK(find_footprints(motion, poses).empty());
        CHECK(place_stride_marks(motion, poses, std::vector<int>{0, 1}).empty());
        CHECK(footprint_at({}, FootSide::Right, 0) == -1);
    }
    SECTION("no joints") {
        Motion motion;
        CHECK(default_trail_joints(motion).empty());
        CHECK(find_footprints(motion, PoseTrack()).empty());
    }
}
