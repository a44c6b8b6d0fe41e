// Foot contacts from FK: against the generated walk's plan, on real walks, in other units
// and up axes, and on hand-made tracks for the gap filling.
#include <catch2/catch.hpp>
#include <cmath>

#include "core/analysis/contacts.h"
#include "core/gen/walk_generator.h"
#include "core/io/motion_file.h"
#include "support.h"

using namespace motex;

namespace {

Motion load(const char* path, const char* asf = "") {
    LoadOptions options;
    if (*asf) options.asf = test::mocap(asf);
    Result<Motion> m = load_motion(test::mocap(path), options);
    if (!m) FAIL(m.error().to_string());
    return std::move(m).value();
}

double fraction(const std::vector<bool>& v) {
    double n = 0;
    for (bool b : v) n += b;
    return v.empty() ? 0.0 : n / double(v.size());
}

// A motion with `frames` rows and three joints (root, left ankle, right ankle) and a
// track where both ankles stand at the origin's floor unless `height` lifts the left one.
struct HandTrack {
    Motion motion;
    PoseTrack poses;
    Feet feet;
};
HandTrack hand_track(const std::vector<double>& left_height_cm) {
    HandTrack h;
    const int n = static_cast<int>(left_height_cm.size());
    for (const char* name : {"root", "l", "r"}) {
        Joint j;
        j.name = name;
        j.parent = h.motion.skeleton.joints.empty() ? -1 : 0;
        h.motion.skeleton.joints.push_back(j);
    }
    h.motion.skeleton.assign_columns();
    h.motion.fps = 120.0;
    h.motion.unit = LengthUnit::centimetres();
    h.motion.frames = FrameImage::Zero(n, 0);
    h.poses = PoseTrack(n, 3);
    for (int t = 0; t < n; ++t) {
        h.poses.frame(t)[1].position = Vec3(10.0, left_height_cm[size_t(t)], 0.0);
        h.poses.frame(t)[2].position = Vec3(-10.0, 0.0, 0.0);
    }
    h.feet.left.ankle = 1;
    h.feet.right.ankle = 2;
    return h;
}

}  // namespace

TEST_CASE("touchdowns are the false-to-true steps", "[contacts]") {
    CHECK(touchdowns({}).empty());
    CHECK(touchdowns({true, true, true}).empty());  // in contact from the start: no landing seen
    CHECK(touchdowns({false, true, true, false, true}) == std::vector<int>{1, 4});
}

TEST_CASE("contacts of the generated walk follow its plan", "[contacts]") {
    WalkParams params;
    params.strides = 6;
    const Motion walk = generate_walk(params);
    const WalkPlan plan = plan_walk(params);
    const PoseTrack poses = forward_kinematics(walk);
    Result<Feet> feet = find_feet(walk.skeleton);
    REQUIRE(feet.ok());
    const FootContacts c = detect_contacts(walk, poses, *feet);
    REQUIRE(c.right.size() == size_t(walk.frame_count()));
    // The sole never goes below y = 0 and the ToeBase is 2 cm above it when planted.
    CHECK(c.ground_height == Approx(2.0).margin(0.5));
    CHECK(estimate_ground_height(walk, poses, *feet) == Approx(c.ground_height));
    // Frame 0 is a right touchdown (not seen: the clip starts there); every later planned
    // right touchdown is found, up to 60 ms early (the foot's last approach is slower than
    // the speed threshold and within the height threshold), and the intervals between them,
    // which are what strides are made of, within 2 frames of the plan's.
    const std::vector<int> right = touchdowns(c.right);
    REQUIRE(right.size() == plan.stride_start_s.size() - 1);
    for (size_t i = 0; i < right.size(); ++i) {
        const double planned = plan.stride_start_s[i + 1] * walk.fps;
        CHECK(right[i] <= planned + 1.0);
        CHECK(right[i] >= planned - 0.06 * walk.fps);
        if (i > 0) CHECK(std::abs((right[i] - right[i - 1]) - plan.stride_duration_s[i] * walk.fps) <= 2.0);
    }
    // The toe is fixed 60% of the stride: the contact covers that, plus the slow last
    // approach before touchdown and first lift after toe-off (measured 0.69).
    CHECK(fraction(c.right) > 0.6);
    CHECK(fraction(c.right) < 0.72);
    CHECK(fraction(c.left) > 0.6);
    CHECK(fraction(c.left) < 0.72);

    SECTION("the same walk in metres gives the same contacts") {
        Motion metres = walk;
        for (Joint& j : metres.skeleton.joints) j.offset *= 0.01;
        for (int col = 0; col < metres.channel_count(); ++col)
            if (is_position(metres.column(col).channel)) metres.frames.col(col) *= 0.01;
        metres.unit = LengthUnit::metres();
        const FootContacts m = detect_contacts(metres, forward_kinematics(metres), *feet);
        CHECK(m.right == c.right);
        CHECK(m.left == c.left);
        CHECK(m.ground_height == Approx(0.02).margin(0.005));
    }
    SECTION("the same walk with Z up gives the same contacts") {
        PoseTrack z_up(poses.frame_count(), poses.joint_count());
        for (int t = 0; t < poses.frame_count(); ++t)
            for (int j = 0; j < poses.joint_count(); ++j) {
                const Vec3 p = poses.at(t, j).position;
                z_up.frame(t)[size_t(j)].position = Vec3(p.x, -p.z, p.y);
            }
        Motion z = walk;
        z.up_axis = UpAxis::Z;
        const FootContacts m = detect_contacts(z, z_up, *feet);
        CHECK(m.right == c.right);
        CHECK(m.left == c.left);
    }
    SECTION("thresholds are settable") {
        ContactParams none;
        none.height_threshold_m = -1.0;  // nothing is that low
        CHECK(fraction(detect_contacts(walk, poses, *feet, none).right) == 0.0);
        ContactParams strict;
        strict.speed_threshold_m_s = 0.05;
        CHECK(fraction(detect_contacts(walk, poses, *feet, strict).right) < fraction(c.right));
        ContactParams loose;
        loose.height_threshold_m = 10.0;
        loose.speed_threshold_m_s = 100.0;
        CHECK(fraction(detect_contacts(walk, poses, *feet, loose).right) == 1.0);
    }
}

TEST_CASE("contacts on real walks alternate left and right", "[contacts]") {
    struct Clip {
        const char* path;
        const char* asf;
        int right_touchdowns;
    };
    const Clip clips[] = {
        {"cmu-amc/mocapPlayer/07_05-walk.amc", "cmu-amc/mocapPlayer/07-walk.asf", 3},
        {"cmu-amc/mocapPlayer/07_01-walk.amc", "cmu-amc/mocapPlayer/07-walk.asf", 2},  // floor rises 5 cm over the clip
        {"cmu-bvh/pybvh/cmu_12_01_walk.bvh", "", 4},
        {"bvh-dialects/bandai-namco/dataset-2_walk_normal_001.bvh", "", 8},
        {"bvh-dialects/games-105/walk_forward.bvh", "", 1},
    };
    for (const Clip& clip : clips) {
        INFO(clip.path);
        const Motion m = load(clip.path, clip.asf);
        Result<Feet> feet = find_feet(m.skeleton);
        REQUIRE(feet.ok());
        const FootContacts c = detect_contacts(m, forward_kinematics(m), *feet);
        const std::vector<int> right = touchdowns(c.right), left = touchdowns(c.left);
        CHECK(int(right.size()) == clip.right_touchdowns);
        // Exactly one left touchdown between two right ones: a stride is two steps.
        for (size_t i = 0; i + 1 < right.size(); ++i) {
            int between = 0;
            for (int t : left) between += t > right[i] && t < right[i + 1];
            CHECK(between == 1);
        }
        // Walking: each foot is down about half of the time (heel strike and toe-off
        // moments are fast or high enough to read as swing), never most of it.
        CHECK(fraction(c.right) > 0.4);
        CHECK(fraction(c.right) < 0.8);
        CHECK(fraction(c.left) > 0.4);
        CHECK(fraction(c.left) < 0.8);
    }
}

TEST_CASE("contacts: short gaps are filled, short blips dropped", "[contacts]") {
    // Left ankle: down 0-29 with a 2-frame lift at 10-11, up 30-59 with a 2-frame dip at
    // 45-46, down again 60-89. Lifts are 20 cm, so also fast.
    std::vector<double> h(90, 0.0);
    for (int t : {10, 11}) h[size_t(t)] = 20.0;
    for (int t = 30; t < 60; ++t) h[size_t(t)] = 20.0 + 10.0 * std::sin(t);
    for (int t : {45, 46}) h[size_t(t)] = 0.0;
    const HandTrack track = hand_track(h);
    ContactParams speed_free;  // the ankle never moves horizontally here
    const FootContacts c = detect_contacts(track.motion, track.poses, track.feet, speed_free);
    CHECK(touchdowns(c.left) == std::vector<int>{60});
    CHECK(c.left[10]);
    CHECK_FALSE(c.left[45]);
    CHECK(fraction(c.right) == 1.0);

    ContactParams raw;
    raw.fill_gaps_frames = 0;
    raw.min_contact_frames = 1;
    CHECK(touchdowns(detect_contacts(track.motion, track.poses, track.feet, raw).left) == std::vector<int>{12, 45, 60});
}

TEST_CASE("contacts: invalid input", "[contacts]") {
    const HandTrack track = hand_track(std::vector<double>(20, 0.0));
    SECTION("no frames") {
        Motion empty = track.motion;
        empty.frames.resize(0, 0);
        const FootContacts c = detect_contacts(empty, PoseTrack(), track.feet);
        CHECK(c.left.empty());
        CHECK(c.right.empty());
        CHECK(estimate_ground_height(empty, PoseTrack(), track.feet) == 0.0);
    }
    SECTION("feet that name no joint of the track are never in contact") {
        Feet wrong;
        wrong.left.ankle = 99;
        wrong.right.ankle = -1;
        wrong.right.toe = -7;
        const FootContacts c = detect_contacts(track.motion, track.poses, wrong);
        CHECK(c.left == std::vector<bool>(20, false));
        CHECK(c.right == std::vector<bool>(20, false));
    }
    SECTION("a track shorter than the motion is read as far as it goes") {
        PoseTrack shorter(5, 3);
        const FootContacts c = detect_contacts(track.motion, shorter, track.feet);
        CHECK(c.left.size() == 5);
    }
    SECTION("a motion without a usable unit or rate gives no contacts") {
        Motion bad = track.motion;
        bad.unit.metres_per_unit = 0.0;
        CHECK(fraction(detect_contacts(bad, track.poses, track.feet).left) == 0.0);
        bad = track.motion;
        bad.fps = std::nan("");
        CHECK(fraction(detect_contacts(bad, track.poses, track.feet).left) == 0.0);
    }
}
