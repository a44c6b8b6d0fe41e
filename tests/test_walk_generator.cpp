// The procedural walk (core/gen/walk_generator.h): skeleton against the real CMU file,
// channels, continuity, planted feet, near-regular strides, determinism, BVH round trip.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "core/fk.h"
#include "core/gen/walk_generator.h"
#include "core/io/bvh.h"
#include "support.h"

using namespace motex;

namespace {

// Heights of the foot joints when the foot is flat on the ground (cm).
constexpr double kAnkleFlat = 8.0;
constexpr double kToeFlat = 2.0;
// Contact thresholds this generator meets (stated in the report): the ball of the foot
// (ToeBase) is planted for the whole stance; the ankle only while the sole is flat; as the
// heel rises it moves on a circle about the ball, ~1 cm/s by 0.5 mm of rise.
constexpr double kToeContactRise = 0.5;     // cm above its flat height
constexpr double kAnkleContactRise = 0.02;  // cm above its flat height
constexpr double kPlantedSpeed = 1.0;       // cm/s

int joint(const Motion& m, const std::string& name) {
    const auto j = m.skeleton.find(name);
    REQUIRE(j.has_value());
    return *j;
}

double horizontal_distance(const Vec3& a, const Vec3& b) { return std::hypot(a.x - b.x, a.z - b.z); }

struct Stats {
    double mean = 0.0;
    double cv = 0.0;
};

Stats stats(const std::vector<double>& v) {
    Stats s;
    for (double x : v) s.mean += x;
    s.mean /= static_cast<double>(v.size());
    double var = 0.0;
    for (double x : v) var += (x - s.mean) * (x - s.mean);
    s.cv = std::sqrt(var / static_cast<double>(v.size() - 1)) / s.mean;
    return s;
}

// Frames where a foot is down: ankle near its flat height, toe down, toe slow.
std::vector<int> touchdown_frames(const Motion& m, const PoseTrack& track, int ankle, int toe) {
    std::vector<int> out;
    bool was_down = true;  // frame 0 is a touchdown by construction; count the later ones
    for (int f = 1; f < m.frame_count(); ++f) {
        const Vec3& a = track.at(f, ankle).position;
        const Vec3& t = track.at(f, toe).position;
        const double speed = horizontal_distance(t, track.at(f - 1, toe).position) * m.fps;
        const bool down = a.y < kAnkleFlat + 0.3 && t.y < kToeFlat + 0.3 && speed < 5.0;
        if (down && !was_down) out.push_back(f);
        was_down = down;
    }
    return out;
}

// Joint names and parent names of the HIERARCHY of a real BVH file, read by a tiny
// brace-counting scan so this test does not depend on the BVH parser.
struct NamedJoint {
    std::string name;
    std::string parent;
};

std::vector<NamedJoint> bvh_hierarchy_names(const std::string& path) {
    std::ifstream in(path);
    REQUIRE(in.good());
    std::vector<NamedJoint> out;
    std::vector<std::string> stack;
    std::string pending;
    std::string token;
    while (in >> token) {
        if (token == "MOTION") break;
        if (token == "ROOT" || token == "JOINT") {
            in >> pending;
        } else if (token == "End") {
            in >> token;  // "Site"
            pending = stack.back() + "_end";
        } else if (token == "{") {
            out.push_back({pending, stack.empty() ? "" : stack.back()});
            stack.push_back(pending);
        } else if (token == "}") {
            stack.pop_back();
        }
    }
    return out;
}

}  // namespace

TEST_CASE("walk skeleton has the CMU joint names and hierarchy", "[walk]") {
    const Skeleton s = walk_skeleton();
    CHECK(s.validate().ok());
    CHECK(s.animated_joint_count() == 31);
    CHECK(s.joint_count() == 38);
    CHECK(s.channel_count() == 96);

    const std::vector<NamedJoint> cmu = bvh_hierarchy_names(test::mocap("cmu-bvh/motion-viewer/07_05.bvh"));
    REQUIRE(cmu.size() == 38);
    for (int j = 0; j < s.joint_count(); ++j) {
        const Joint& ours = s.joints[size_t(j)];
        INFO("joint " << j << " " << ours.name);
        CHECK(ours.name == cmu[size_t(j)].name);
        CHECK((ours.parent < 0 ? std::string() : s.joints[size_t(ours.parent)].name) == cmu[size_t(j)].parent);
    }

    const Joint& hips = s.joints[0];
    CHECK(hips.channels == std::vector<ChannelType>{ChannelType::Xposition, ChannelType::Yposition,
                                                    ChannelType::Zposition, ChannelType::Zrotation,
                                                    ChannelType::Yrotation, ChannelType::Xrotation});
    for (const Joint& j : s.joints) {
        if (j.is_end_site || j.parent < 0) continue;
        CHECK(j.channels ==
              std::vector<ChannelType>{ChannelType::Zrotation, ChannelType::Yrotation, ChannelType::Xrotation});
        CHECK(j.rotation_order.name() == "ZYX");
    }

    // A ~1.75 m person: head top in the rest pose (Hips at its walking height of ~97 cm).
    const std::vector<Vec3> rest = rest_positions(s);
    const double head_top = rest[size_t(*s.find("Head_end"))].y;
    const double ankle = rest[size_t(*s.find("LeftFoot"))].y;
    const double toe = rest[size_t(*s.find("LeftToeBase"))].y;
    CHECK(head_top - (ankle - kAnkleFlat) == Approx(175.0).margin(3.0));
    CHECK(ankle - toe == Approx(kAnkleFlat - kToeFlat));
}

TEST_CASE("walk: channels, frame count, continuity, progression", "[walk]") {
    const WalkParams params;  // 24 strides, 120 fps, seed 1
    const Motion m = generate_walk(params);
    const WalkPlan plan = plan_walk(params);
    CHECK(m.validate().ok());
    CHECK(m.warnings.empty());
    CHECK(m.source_format == "generated");
    CHECK(m.unit.name == "cm");
    CHECK(m.up_axis == UpAxis::Y);
    CHECK(m.fps == 120.0);
    CHECK(m.channel_count() == 96);

    REQUIRE(plan.stride_duration_s.size() == 24);
    double total = 0.0;
    for (double d : plan.stride_duration_s) total += d;
    CHECK(total == Approx(24 * 1.1).epsilon(0.05));
    CHECK(plan.stride_start_s.back() == Approx(total));
    CHECK(m.frame_count() == static_cast<int>(std::floor(total * 120.0 + 1e-9)) + 1);
    CHECK(m.frame_count() == plan.frame_count);

    double max_rotation_step = 0.0;
    double max_position_step = 0.0;
    for (int c = 0; c < m.channel_count(); ++c) {
        const bool rotation = is_rotation(m.column(c).channel);
        for (int f = 0; f < m.frame_count(); ++f) {
            REQUIRE(std::isfinite(m.frames(f, c)));
            if (f == 0) continue;
            const double step = std::abs(m.frames(f, c) - m.frames(f - 1, c));
            (rotation ? max_rotation_step : max_position_step) =
                std::max(rotation ? max_rotation_step : max_position_step, step);
        }
    }
    CHECK(max_rotation_step < 10.0);
    CHECK(max_position_step < 2.0);  // 1.27 m/s is 1.06 cm per frame

    // The root walks along +Z by strides x stride length, staying near the line X = 0.
    const int last = m.frame_count() - 1;
    const double advance = m.frames(last, 2) - m.frames(0, 2);
    CHECK(advance == Approx(24 * 140.0).epsilon(0.05));
    for (int f = 0; f < m.frame_count(); ++f) {
        REQUIRE(std::abs(m.frames(f, 0)) < 6.0);
        REQUIRE(m.frames(f, 1) > 85.0);
        REQUIRE(m.frames(f, 1) < 99.0);
    }
}

TEST_CASE("walk: plausible gait", "[walk]") {
    const Motion m = generate_walk(WalkParams{});
    const PoseTrack track = forward_kinematics(m);
    const int knee = m.column_of(joint(m, "RightLeg"), ChannelType::Xrotation);
    const int left_arm = joint(m, "LeftArm");
    const int left_hand = joint(m, "LeftHand");
    const int left_ankle = joint(m, "LeftFoot");
    const int hips = joint(m, "Hips");

    // Knee: never straight or hyperextended, flexed ~60 degrees in swing (real: 55-65).
    double knee_min = 1e9, knee_max = -1e9, bob_min = 1e9, bob_max = -1e9;
    for (int f = 0; f < m.frame_count(); ++f) {
        knee_min = std::min(knee_min, m.frames(f, knee));
        knee_max = std::max(knee_max, m.frames(f, knee));
        bob_min = std::min(bob_min, m.frames(f, 1));
        bob_max = std::max(bob_max, m.frames(f, 1));
    }
    CHECK(knee_min > 5.0);
    CHECK(knee_max > 50.0);
    CHECK(knee_max < 75.0);
    CHECK(bob_max - bob_min > 2.5);  // pelvis bob (real: ~4-5 cm peak to peak)
    CHECK(bob_max - bob_min < 9.0);

    // Arms swing against the legs: the left hand is forward (relative to the pelvis) when
    // the left foot is behind, i.e. their forward offsets are anti-correlated.
    std::vector<double> hand, foot;
    for (int f = 0; f < m.frame_count(); ++f) {
        hand.push_back(track.at(f, left_hand).position.z - track.at(f, hips).position.z);
        foot.push_back(track.at(f, left_ankle).position.z - track.at(f, hips).position.z);
    }
    const Stats hs = stats(hand), fs = stats(foot);
    double cov = 0.0, vh = 0.0, vf = 0.0;
    for (size_t i = 0; i < hand.size(); ++i) {
        cov += (hand[i] - hs.mean) * (foot[i] - fs.mean);
        vh += (hand[i] - hs.mean) * (hand[i] - hs.mean);
        vf += (foot[i] - fs.mean) * (foot[i] - fs.mean);
    }
    CHECK(cov / std::sqrt(vh * vf) < -0.8);
    // The hand hangs near the hip, not out in a T-pose.
    CHECK(track.at(0, left_hand).position.y < track.at(0, left_arm).position.y - 40.0);

    // Spine twist counters the pelvis yaw.
    const int hips_yaw = m.column_of(hips, ChannelType::Yrotation);
    const int spine_yaw = m.column_of(joint(m, "Spine"), ChannelType::Yrotation);
    double hy = 0.0, sy = 0.0;
    for (int f = 0; f < m.frame_count(); ++f) {
        hy += m.frames(f, hips_yaw) * m.frames(f, spine_yaw);
        sy += m.frames(f, spine_yaw) * m.frames(f, spine_yaw);
    }
    CHECK(hy < 0.0);
    CHECK(sy / m.frame_count() > 1.0);  // twists by more than a degree RMS
}

TEST_CASE("walk: feet are planted in contact and never under the ground", "[walk]") {
    const WalkParams params;
    const Motion m = generate_walk(params);
    const WalkPlan plan = plan_walk(params);
    const PoseTrack track = forward_kinematics(m);

    double worst_toe_speed = 0.0, worst_ankle_speed = 0.0, worst_toe_drift = 0.0, lowest = 1e9;
    int toe_contact_frames = 0, ankle_contact_frames = 0, stances = 0;
    for (const char* side : {"Left", "Right"}) {
        const int ankle = joint(m, std::string(side) + "Foot");
        const int toe = joint(m, std::string(side) + "ToeBase");
        const int tip = joint(m, std::string(side) + "ToeBase_end");
        Vec3 run_start(0.0);
        bool in_run = false;
        for (int f = 0; f < m.frame_count(); ++f) {
            const Vec3& a = track.at(f, ankle).position;
            const Vec3& t = track.at(f, toe).position;
            lowest = std::min({lowest, a.y - kAnkleFlat, t.y - kToeFlat, track.at(f, tip).position.y - kToeFlat});
            const bool toe_down = t.y < kToeFlat + kToeContactRise;
            if (toe_down && !in_run) {
                run_start = t;
                ++stances;
            }
            in_run = toe_down;
            if (toe_down) worst_toe_drift = std::max(worst_toe_drift, horizontal_distance(t, run_start));
            if (f == 0) continue;
            const Vec3& t0 = track.at(f - 1, toe).position;
            const Vec3& a0 = track.at(f - 1, ankle).position;
            if (toe_down && t0.y < kToeFlat + kToeContactRise) {
                ++toe_contact_frames;
                worst_toe_speed = std::max(worst_toe_speed, horizontal_distance(t, t0) * m.fps);
            }
            if (a.y < kAnkleFlat + kAnkleContactRise && a0.y < kAnkleFlat + kAnkleContactRise) {
                ++ankle_contact_frames;
                worst_ankle_speed = std::max(worst_ankle_speed, horizontal_distance(a, a0) * m.fps);
            }
        }
    }
    std::printf(
        "walk feet: %d stances, toe contact frames %d, worst toe speed %.2e cm/s, worst toe drift per "
        "stance %.2e cm; ankle flat frames %d, worst ankle speed %.3f cm/s; lowest foot joint %.2e cm "
        "relative to flat\n",
        stances, toe_contact_frames, worst_toe_speed, worst_toe_drift, ankle_contact_frames, worst_ankle_speed, lowest);
    CHECK(stances >= 48);
    CHECK(toe_contact_frames > m.frame_count());  // each foot is down ~60% of the time
    CHECK(ankle_contact_frames > m.frame_count() / 2);
    CHECK(worst_toe_speed < kPlantedSpeed);
    CHECK(worst_ankle_speed < kPlantedSpeed);
    CHECK(worst_toe_drift < 0.05);  // < 0.5 mm over a stance
    CHECK(lowest > -0.1);           // no foot joint sinks more than 1 mm below its flat height

    // The IK puts the ankle exactly on the planned footstep while the foot is flat (the
    // first quarter of each stance).
    const int right_ankle = joint(m, "RightFoot");
    double worst_ik = 0.0;
    for (size_t i = 0; i + 1 < plan.stride_start_s.size(); ++i) {
        const int first = static_cast<int>(std::ceil(plan.stride_start_s[i] * m.fps));
        const int end =
            static_cast<int>(std::floor((plan.stride_start_s[i] + 0.2 * plan.stride_duration_s[i]) * m.fps));
        for (int f = first; f <= end; ++f)
            worst_ik = std::max(worst_ik, glm::length(track.at(f, right_ankle).position - plan.right_footsteps[i]));
    }
    CHECK(worst_ik < 1e-6);
}

TEST_CASE("walk: near-regular strides detected from FK", "[walk]") {
    const WalkParams params;
    const Motion m = generate_walk(params);
    const WalkPlan plan = plan_walk(params);
    const PoseTrack track = forward_kinematics(m);
    const int ankle = joint(m, "RightFoot");
    const int toe = joint(m, "RightToeBase");
    const std::vector<int> touchdowns = touchdown_frames(m, track, ankle, toe);
    REQUIRE(touchdowns.size() >= 20);

    std::vector<double> intervals, lengths;
    for (size_t i = 1; i < touchdowns.size(); ++i) {
        intervals.push_back((touchdowns[i] - touchdowns[i - 1]) / m.fps);
        lengths.push_back(track.at(touchdowns[i], ankle).position.z - track.at(touchdowns[i - 1], ankle).position.z);
    }
    const Stats duration = stats(intervals);
    const Stats length = stats(lengths);
    std::printf("walk strides: %zu right touchdowns; duration mean %.4f s CV %.2f%%; length mean %.2f cm CV %.2f%%\n",
                touchdowns.size(), duration.mean, 100 * duration.cv, length.mean, 100 * length.cv);
    CHECK(duration.mean == Approx(1.1).epsilon(0.03));
    CHECK(duration.cv > 0.01);
    CHECK(duration.cv < 0.10);
    CHECK(length.mean == Approx(140.0).epsilon(0.03));
    CHECK(length.cv > 0.01);
    CHECK(length.cv < 0.10);

    // Each detected touchdown is the planned one (within two frames: the foot settles).
    for (size_t i = 0; i < touchdowns.size(); ++i) {
        const double t = touchdowns[i] / m.fps;
        const double nearest = *std::min_element(plan.stride_start_s.begin(), plan.stride_start_s.end(),
                                                 [t](double a, double b) { return std::abs(a - t) < std::abs(b - t); });
        CHECK(std::abs(nearest - t) <= 2.0 / m.fps);
    }
    // The variation is real: consecutive planned strides differ.
    for (size_t i = 1; i < plan.stride_length_cm.size(); ++i) {
        CHECK(std::abs(plan.stride_length_cm[i] - plan.stride_length_cm[i - 1]) > 1e-3);
        CHECK(std::abs(plan.stride_duration_s[i] - plan.stride_duration_s[i - 1]) > 1e-6);
    }
    CHECK(stats(plan.arm_swing_scale).cv > 0.01);
}

TEST_CASE("walk: arm swing amplitude follows the planned per-stride scale", "[walk]") {
    const WalkParams params;
    const Motion m = generate_walk(params);
    const WalkPlan plan = plan_walk(params);
    const PoseTrack track = forward_kinematics(m);
    const int hand = joint(m, "LeftHand");
    const int chest = joint(m, "Spine1");
    // Per stride, the hand's forward range relative to the chest.
    std::vector<double> range, scale;
    for (size_t i = 0; i + 1 < plan.stride_start_s.size(); ++i) {
        double lo = 1e9, hi = -1e9;
        for (int f = static_cast<int>(plan.stride_start_s[i] * m.fps); f < plan.stride_start_s[i + 1] * m.fps; ++f) {
            const double z = track.at(f, hand).position.z - track.at(f, chest).position.z;
            lo = std::min(lo, z);
            hi = std::max(hi, z);
        }
        range.push_back(hi - lo);
        scale.push_back(plan.arm_swing_scale[i]);
    }
    const Stats rs = stats(range), ss = stats(scale);
    double cov = 0.0, vr = 0.0, vs = 0.0;
    for (size_t i = 0; i < range.size(); ++i) {
        cov += (range[i] - rs.mean) * (scale[i] - ss.mean);
        vr += (range[i] - rs.mean) * (range[i] - rs.mean);
        vs += (scale[i] - ss.mean) * (scale[i] - ss.mean);
    }
    std::printf("walk arms: hand swing range mean %.1f cm CV %.2f%%, correlation with plan %.3f\n", rs.mean,
                100 * rs.cv, cov / std::sqrt(vr * vs));
    CHECK(rs.mean > 25.0);  // real: ~30-40 cm hand excursion at this speed
    CHECK(rs.cv > 0.01);
    CHECK(cov / std::sqrt(vr * vs) > 0.9);
}

TEST_CASE("walk: deterministic per seed, different across seeds", "[walk]") {
    WalkParams params;
    params.strides = 6;
    const Motion a = generate_walk(params);
    const Motion b = generate_walk(params);
    REQUIRE(a.frame_count() == b.frame_count());
    CHECK(a.frames == b.frames);

    params.seed = 2;
    const Motion c = generate_walk(params);
    const WalkPlan pa = plan_walk(WalkParams{6});
    const WalkPlan pc = plan_walk(params);
    CHECK(pa.stride_length_cm != pc.stride_length_cm);
    const int frames = std::min(a.frame_count(), c.frame_count());
    CHECK((a.frames.topRows(frames) - c.frames.topRows(frames)).cwiseAbs().maxCoeff() > 1.0);

    // No variation: identical strides, so the touchdown intervals are regular.
    params.variation = 0.0;
    const WalkPlan regular = plan_walk(params);
    for (double d : regular.stride_duration_s) CHECK(d == Approx(1.1).epsilon(1e-12));
    for (double l : regular.stride_length_cm) CHECK(l == Approx(140.0).epsilon(1e-12));
}

TEST_CASE("walk: other parameters stay planted and reachable", "[walk]") {
    for (const auto& [length, duration] : {std::pair{0.8, 1.3}, std::pair{1.6, 1.0}, std::pair{1.4, 0.8}}) {
        WalkParams params;
        params.strides = 4;
        params.stride_length_m = length;
        params.stride_duration_s = duration;
        params.fps = 60;
        const Motion m = generate_walk(params);
        const WalkPlan plan = plan_walk(params);
        const PoseTrack track = forward_kinematics(m);
        INFO("stride " << length << " m in " << duration << " s");
        REQUIRE(m.validate().ok());
        const int ankle = joint(m, "RightFoot");
        double worst = 0.0;
        for (size_t i = 0; i < plan.stride_start_s.size(); ++i) {
            const int f = static_cast<int>(std::ceil(plan.stride_start_s[i] * m.fps));
            if (f < m.frame_count() && f / m.fps < plan.stride_start_s[i] + 0.1 * duration)
                worst = std::max(worst, glm::length(track.at(f, ankle).position - plan.right_footsteps[i]));
        }
        CHECK(worst < 1e-6);
        CHECK(m.frames(m.frame_count() - 1, 2) - m.frames(0, 2) == Approx(4 * length * 100).epsilon(0.08));
    }
}

TEST_CASE("walk: BVH write and parse round-trips the generated walk", "[walk][bvh]") {
    WalkParams params;
    params.strides = 3;
    const Motion m = generate_walk(params);
    const std::string text = write_bvh(m);
    const Result<Motion> back = parse_bvh(text, "walk.bvh");
    REQUIRE(back.ok());
    REQUIRE(back->frame_count() == m.frame_count());
    REQUIRE(back->channel_count() == m.channel_count());
    CHECK(back->fps == Approx(m.fps).epsilon(1e-6));
    CHECK(back->skeleton.animated_joint_count() == 31);
    for (int j = 0; j < m.skeleton.joint_count(); ++j) {
        CHECK(back->skeleton.joints[size_t(j)].name == m.skeleton.joints[size_t(j)].name);
        CHECK(glm::length(back->skeleton.joints[size_t(j)].offset - m.skeleton.joints[size_t(j)].offset) < 1e-9);
    }
    CHECK((back->frames - m.frames).cwiseAbs().maxCoeff() < 1e-5);
}

TEST_CASE("walk: invalid parameters are reported, not crashed on", "[walk]") {
    auto problem = [](auto edit) {
        WalkParams p;
        edit(p);
        const Status valid = check_walk_params(p);
        return valid ? std::string() : valid.error().message;
    };
    CHECK(check_walk_params(WalkParams{}).ok());
    CHECK_THAT(problem([](WalkParams& p) { p.strides = 0; }), Catch::StartsWith("expected strides"));
    CHECK_THAT(problem([](WalkParams& p) { p.strides = -5; }), Catch::StartsWith("expected strides"));
    CHECK_THAT(problem([](WalkParams& p) { p.fps = 0; }), Catch::StartsWith("expected fps"));
    CHECK_THAT(problem([](WalkParams& p) { p.stride_length_m = std::nan(""); }),
               Catch::StartsWith("expected stride_length_m"));
    CHECK_THAT(problem([](WalkParams& p) { p.stride_duration_s = 1e300; }),
               Catch::StartsWith("expected stride_duration_s"));
    CHECK_THAT(problem([](WalkParams& p) { p.variation = -0.01; }), Catch::StartsWith("expected variation"));
    CHECK_THAT(problem([](WalkParams& p) { p.arm_swing_deg = 90; }), Catch::StartsWith("expected arm_swing_deg"));
    CHECK_THAT(problem([](WalkParams& p) {
                   p.strides = 2000;
                   p.fps = 1000;
               }),
               Catch::StartsWith("expected at most 200000 frames"));

    WalkParams bad;
    bad.fps = -3;
    const Motion m = generate_walk(bad);
    CHECK(m.frame_count() == 0);
    CHECK(m.channel_count() == 96);
    REQUIRE(m.warnings.size() == 1);
    CHECK_THAT(m.warnings[0], Catch::StartsWith("expected fps"));
    CHECK(plan_walk(bad).stride_start_s.empty());
    CHECK(plan_walk(bad).frame_count == 0);
}
