// Foot cleanup and the two-bone IK under it: exact geometry on hand-made legs, then real
// walks (CMU BVH, CMU ASF/AMC with axis pre-rotations, Bandai, games-105) clean and with
// skate added, and bad input.
#include <catch2/catch.hpp>
#include <chrono>
#include <cmath>
#include <set>

#include "core/analysis/contacts.h"
#include "core/analysis/feet.h"
#include "core/analysis/metrics.h"
#include "core/fk.h"
#include "core/ik.h"
#include "core/io/motion_file.h"
#include "core/root_motion.h"
#include "core/synth/cleanup.h"
#include "core/synth/synthesis.h"
#include "support.h"

using namespace motex;

namespace {

Motion load(const std::string& path, const std::string& asf = "") {
    LoadOptions options;
    if (!asf.empty()) options.asf = test::mocap(asf);
    Result<Motion> m = load_motion(test::mocap(path), options);
    if (!m) FAIL(m.error().to_string());
    Motion motion = std::move(m).value();
    // The cgspeed conversions start with a synthetic T-pose frame (mocap README, Traps).
    if (path.find("cmu-bvh/") == 0) motion.frames = FrameImage(motion.frames.bottomRows(motion.frame_count() - 1));
    return motion;
}

struct Clip {
    const char* path;
    const char* asf;
};
const Clip kClips[] = {
    {"cmu-bvh/motion-viewer/07_05.bvh", ""},
    {"bvh-dialects/bandai-namco/dataset-2_walk_normal_001.bvh", ""},
    {"cmu-amc/mocapPlayer/07_05-walk.amc", "cmu-amc/mocapPlayer/07-walk.asf"},
    {"bvh-dialects/games-105/walk_forward.bvh", ""},
};

Feet feet_of(const Motion& m) {
    Result<Feet> f = find_feet(m.skeleton);
    if (!f) FAIL(f.error().to_string());
    return *f;
}

// The feet slide: the root (and so the whole body) is pushed sideways by a sine, which a
// planted foot follows. Amplitude in metres, period in seconds.
Motion with_skate(const Motion& clean, double amplitude_m, double period_s) {
    Motion m = clean;
    const int root = root_motion_joint(m);
    const int column = m.column_of(root, m.up_axis == UpAxis::Y ? ChannelType::Xposition : ChannelType::Yposition);
    REQUIRE(column >= 0);
    const double amplitude = amplitude_m / m.unit.metres_per_unit;
    for (int t = 0; t < m.frame_count(); ++t)
        m.frames(t, column) += amplitude * std::sin(2.0 * kPi * t / (period_s * m.fps));
    return m;
}

std::set<int> leg_columns(const Motion& m, const Feet& feet) {
    std::set<int> out;
    for (const FootJoints& f : {feet.left, feet.right})
        for (int j : {f.hip, f.knee, f.ankle}) {
            const Joint& joint = m.skeleton.joints[size_t(j)];
            for (size_t i = 0; i < joint.channels.size(); ++i) out.insert(joint.first_column + int(i));
        }
    return out;
}

double max_step(const FrameImage& frames, int column) {
    double worst = 0.0;
    for (Eigen::Index t = 1; t < frames.rows(); ++t)
        worst = std::max(worst, std::abs(frames(t, column) - frames(t - 1, column)));
    return worst;
}

// Largest change of a bone's length (hip-knee, knee-ankle) between two motions, any frame.
double bone_length_change(const Motion& a, const Motion& b, const Feet& feet) {
    const PoseTrack pa = forward_kinematics(a), pb = forward_kinematics(b);
    double worst = 0.0;
    for (int t = 0; t < a.frame_count(); ++t)
        for (const FootJoints& f : {feet.left, feet.right})
            for (auto [p, c] : {std::pair{f.hip, f.knee}, std::pair{f.knee, f.ankle}}) {
                const double la = glm::length(pa.at(t, c).position - pa.at(t, p).position);
                const double lb = glm::length(pb.at(t, c).position - pb.at(t, p).position);
                worst = std::max(worst, std::abs(la - lb));
            }
    return worst;
}

// Per contact of the input (with the cleanup's contact parameters), the largest horizontal
// distance of the cleaned ankle from its mean over that contact, in mm.
double worst_contact_drift_mm(const Motion& input, const Motion& cleaned, const Feet& feet,
                              const ContactParams& params) {
    const FootContacts contacts = detect_contacts(input, forward_kinematics(input), feet, params);
    const PoseTrack poses = forward_kinematics(cleaned);
    const Vec3 up = input.up_axis == UpAxis::Y ? Vec3(0, 1, 0) : Vec3(0, 0, 1);
    double worst = 0.0;
    for (auto [flags, ankle] :
         {std::pair{&contacts.left, feet.left.ankle}, std::pair{&contacts.right, feet.right.ankle}}) {
        const int n = static_cast<int>(flags->size());
        for (int t = 0; t < n;) {
            if (!(*flags)[size_t(t)]) {
                ++t;
                continue;
            }
            int end = t;
            Vec3 sum(0.0);
            for (; end < n && (*flags)[size_t(end)]; ++end) {
                const Vec3 p = poses.at(end, ankle).position;
                sum += p - glm::dot(p, up) * up;
            }
            const Vec3 mean = sum / double(end - t);
            for (int k = t; k < end; ++k) {
                const Vec3 p = poses.at(k, ankle).position;
                worst = std::max(worst, glm::length(p - glm::dot(p, up) * up - mean));
            }
            t = end;
        }
    }
    return worst * input.unit.metres_per_unit * 1000.0;
}

}  // namespace

TEST_CASE("rotation_between is the shortest exact rotation", "[ik]") {
    const Quat q = rotation_between(Vec3(2, 0, 0), Vec3(0, 3, 0));
    CHECK(glm::length(q * Vec3(1, 0, 0) - Vec3(0, 1, 0)) < 1e-12);
    CHECK(glm::length(q * Vec3(0, 0, 1) - Vec3(0, 0, 1)) < 1e-12);  // the axis is their normal
    const Quat half = rotation_between(Vec3(1, 0, 0), Vec3(-1, 0, 0));
    CHECK(glm::length(half * Vec3(1, 0, 0) - Vec3(-1, 0, 0)) < 1e-12);
    const Quat none = rotation_between(Vec3(0, 0, 0), Vec3(1, 0, 0));
    CHECK(none.w == 1.0);
}

TEST_CASE("two-bone IK reaches a target and keeps bone lengths and the knee plane", "[ik]") {
    const Vec3 hip(0, 0, 0), knee(0, -0.4, 0.1), ankle(0, -0.8, 0.0);
    const Vec3 hinge(1, 0, 0);
    SECTION("reachable") {
        const Vec3 target(0.1, -0.7, 0.15);
        const TwoBoneSolution s = solve_two_bone_ik(hip, knee, ankle, target, hinge);
        REQUIRE(s.reached);
        const Vec3 new_knee = hip + s.swing * (knee - hip);
        const Vec3 new_ankle = hip + s.swing * (knee - hip + glm::angleAxis(s.bend, hinge) * (ankle - knee));
        CHECK(glm::length(new_ankle - target) < 1e-12);
        CHECK(glm::length(new_knee - hip) == Approx(glm::length(knee - hip)).epsilon(1e-12));
        CHECK(glm::length(new_ankle - new_knee) == Approx(glm::length(ankle - knee)).epsilon(1e-12));
        // The target is 0.7228 from the hip: the knee bends more (the leg was 0.8 long).
        CHECK(std::abs(s.bend) > 0.05);
        CHECK(std::abs(s.bend) < 0.6);
    }
    SECTION("the same target gives no change") {
        const TwoBoneSolution s = solve_two_bone_ik(hip, knee, ankle, ankle, hinge);
        CHECK(s.reached);
        CHECK(std::abs(s.bend) < 1e-9);
        CHECK(std::abs(s.swing.w) == Approx(1.0).epsilon(1e-12));
    }
    SECTION("out of reach: the leg straightens towards the target") {
        const Vec3 target(0, -2.0, 0);
        const TwoBoneSolution s = solve_two_bone_ik(hip, knee, ankle, target, hinge);
        CHECK_FALSE(s.reached);
        const Vec3 new_ankle = hip + s.swing * (knee - hip + glm::angleAxis(s.bend, hinge) * (ankle - knee));
        const double full = glm::length(knee - hip) + glm::length(ankle - knee);
        CHECK(glm::length(new_ankle - hip) == Approx(full).epsilon(1e-9));
        CHECK(glm::length(glm::normalize(new_ankle) - Vec3(0, -1, 0)) < 1e-9);
    }
}

TEST_CASE("cleanup rejects bad input", "[cleanup]") {
    SECTION("zero frames") {
        Motion m = load("bvh-dialects/games-105/walk_forward.bvh");
        m.frames.resize(0, m.channel_count());
        Result<CleanupReport> r = cleanup_feet(m);
        REQUIRE_FALSE(r);
        CHECK(r.error().message.find("expected") == 0);
    }
    SECTION("no feet") {
        Motion m;
        for (const char* name : {"root", "arm"}) {
            Joint j;
            j.name = name;
            j.parent = m.skeleton.joints.empty() ? -1 : 0;
            j.channels = {ChannelType::Zrotation, ChannelType::Xrotation, ChannelType::Yrotation};
            j.offset = Vec3(0, -10, 0);
            m.skeleton.joints.push_back(j);
        }
        m.skeleton.assign_columns();
        m.frames = FrameImage::Zero(10, m.skeleton.channel_count());
        m.unit = LengthUnit::centimetres();
        const FrameImage before = m.frames;
        Result<CleanupReport> r = cleanup_feet(m);
        REQUIRE_FALSE(r);
        CHECK_FALSE(r.error().message.empty());
        CHECK(m.frames == before);
    }
    SECTION("a leg without rotation channels") {
        Motion m = load("bvh-dialects/games-105/walk_forward.bvh");
        const int knee = *m.skeleton.find("lKnee");
        Joint& joint = m.skeleton.joints[size_t(knee)];
        // Drop the knee's channels and their columns: a rigid knee cannot bend.
        FrameImage frames(m.frame_count(), m.channel_count() - 3);
        frames << m.frames.leftCols(joint.first_column), m.frames.rightCols(m.channel_count() - joint.first_column - 3);
        joint.channels.clear();
        m.skeleton.assign_columns();
        m.frames = frames;
        REQUIRE(m.validate().ok());
        Result<CleanupReport> r = cleanup_feet(m);
        REQUIRE_FALSE(r);
        CHECK(r.error().message.find("expected rotation channels on the hip and knee above the left ankle") == 0);
    }
    SECTION("a non-finite value") {
        Motion m = load("bvh-dialects/games-105/walk_forward.bvh");
        m.frames(3, 7) = NAN;
        REQUIRE_FALSE(cleanup_feet(m));
    }
}

namespace {

struct AnkleMove {
    double max_mm = 0.0;
    double mean_mm = 0.0;
};
// World displacement of the ankles between two motions of one skeleton, over all frames.
AnkleMove ankle_move(const Motion& a, const Motion& b, const Feet& feet) {
    const PoseTrack pa = forward_kinematics(a), pb = forward_kinematics(b);
    AnkleMove out;
    for (int t = 0; t < a.frame_count(); ++t)
        for (int j : {feet.left.ankle, feet.right.ankle}) {
            const double d = glm::length(pa.at(t, j).position - pb.at(t, j).position) * a.unit.metres_per_unit * 1000.0;
            out.max_mm = std::max(out.max_mm, d);
            out.mean_mm += d / (2.0 * a.frame_count());
        }
    return out;
}

struct Expectation {
    Clip clip;
    double ratio_fraction;   // after / before refined skate ratio at most this
    double excess_fraction;  // sliding above the clean walk's, after / before, at most this
    double pin_error_mm;     // the pinned joint's largest miss: the low-pass of the leg changes
                             // rounds a pin's ends (ASF feet have 2 DOF: approximate)
    bool restored = false;   // the guards restore both legs (pins there would raise jerk or GMD skate)
};
// Measured (RelWithDebInfo, sine skate 6 cm / 0.8 s; GMD ratio, refined ratio, sliding):
// 07_05 GMD 0.089 -> 0.039 (clean 0.041), sliding 0.69 -> 0.32 mm (clean 0.27), pin error
// 13 mm; Bandai GMD 0.34 -> 0.20 (clean 0.29), 20.8 -> 12.8 mm (clean 11.5), pin error 21 mm.
const Expectation kExpected[] = {
    {kClips[0], 0.4, 0.2, 25.0},
    {kClips[1], 0.4, 0.2, 40.0},
    {kClips[2], 0.4, 0.2, 40.0},
    // games-105's 99 frames at 100 fps with the sine: no low-pass the guard tries keeps jerk within
    // 4%, so both legs are restored and the walk is left as it was.
    {kClips[3], 0.4, 0.7, 25.0, true},
};

}  // namespace

TEST_CASE("cleanup pins skating feet on real walks", "[cleanup]") {
    for (const Expectation& e : kExpected) {
        DYNAMIC_SECTION(e.clip.path) {
            const Motion clean = load(e.clip.path, e.clip.asf);
            const Feet feet = feet_of(clean);
            const Motion skating = with_skate(clean, 0.06, 0.8);
            Motion cleaned = skating;
            const auto start = std::chrono::steady_clock::now();
            Result<CleanupReport> r = cleanup_feet(cleaned);
            const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
            REQUIRE(r);
            const CleanupReport& rep = *r;
            Motion clean_out = clean;
            Result<CleanupReport> rc = cleanup_feet(clean_out);
            REQUIRE(rc);
            WARN(e.clip.path << ": skating ratio " << rep.before.ratio << " -> " << rep.after.ratio << ", sliding "
                             << rep.before.sliding_mm << " -> " << rep.after.sliding_mm << " mm (clean "
                             << rc->before.sliding_mm << " -> " << rc->after.sliding_mm << ", ratio "
                             << rc->before.ratio << " -> " << rc->after.ratio << ", ankles move "
                             << ankle_move(clean, clean_out, feet).mean_mm << " mm on average, at most "
                             << ankle_move(clean, clean_out, feet).max_mm << " mm); contacts "
                             << rep.left.contacts_locked << "+" << rep.right.contacts_locked << ", pin error "
                             << rep.left.max_pin_error_mm << "/" << rep.right.max_pin_error_mm << " mm, reverted "
                             << rep.left.reverted << rep.right.reverted << "; "
                             << 1000.0 * seconds / clean.frame_count() << " s per 1000 frames");

            SECTION("restored by the guards: left exactly as it was") {
                if (e.restored) {
                    CHECK(rep.left.reverted);
                    CHECK(rep.right.reverted);
                    CHECK(cleaned.frames == skating.frames);
                    CHECK(rep.after.ratio == rep.before.ratio);
                }
            }
            if (e.restored) continue;
            SECTION("skate goes far down, never up, and jerk stays within 5%") {
                CHECK(rep.before.ratio > 0.01);
                CHECK(rep.before.refined_ratio > 0.01);
                CHECK(rep.after.refined_ratio <= e.ratio_fraction * rep.before.refined_ratio);
                // The goal against the clean walk: GMD skate and swing-foot drag at most +0.01.
                CHECK(rep.after.ratio <= rc->before.ratio + 0.01);
                CHECK(rep.after.swing_drag_ratio <= rc->before.swing_drag_ratio + 0.01);
                CHECK(rep.jerk_mean_ratio <= 1.05);
                CHECK(rep.jerk_p99_ratio <= 1.05);
                CHECK(rep.after.sliding_mm <= rep.before.sliding_mm);
                CHECK(rep.after.sliding_mm - rc->before.sliding_mm <=
                      e.excess_fraction * (rep.before.sliding_mm - rc->before.sliding_mm));
                CHECK(rep.left.contacts_locked >= 1);
                CHECK(rep.right.contacts_locked >= 1);
                for (const FootCleanup* f : {&rep.left, &rep.right})
                    if (!f->reverted) CHECK(f->max_pin_error_mm < e.pin_error_mm);
            }
            SECTION("only leg rotations change; bones keep their lengths; angles stay continuous") {
                CHECK(cleaned.frames.allFinite());
                CHECK(bone_length_change(skating, cleaned, feet) < 1e-9 / skating.unit.metres_per_unit);
                const std::set<int> legs = leg_columns(skating, feet);
                int changed_outside = 0;
                for (int c = 0; c < skating.channel_count(); ++c) {
                    if (!legs.count(c) || !is_rotation(skating.column(c).channel))
                        changed_outside += cleaned.frames.col(c) != skating.frames.col(c);
                }
                CHECK(changed_outside == 0);
                CHECK(cleaned.frames != skating.frames);
                // No wrap or Euler flip (those jump by 100+ degrees); the pins may bend a knee
                // faster than the input did at heel strike (Bandai at 30 fps: 24 against 18).
                double input_step = 0.0;
                for (int c : legs) input_step = std::max(input_step, max_step(skating.frames, c));
                for (int c : legs) CHECK(max_step(cleaned.frames, c) <= 1.5 * input_step);
            }
            SECTION("a heel-only pin holds the ankle still through each contact") {
                CleanupParams heel_only;
                heel_only.pin_toes = false;
                heel_only.never_worse = false;
                heel_only.smoothing_seconds = 0.0;  // no low-pass: the pins hold exactly
                heel_only.max_jerk_ratio = 1e9;
                Motion pinned = skating;
                REQUIRE(cleanup_feet(pinned, heel_only));
                CHECK(worst_contact_drift_mm(skating, skating, feet, heel_only.contacts) > 50.0);
                CHECK(worst_contact_drift_mm(skating, pinned, feet, heel_only.contacts) < 1e-6);
            }
            SECTION("a clean walk stays nearly unchanged and no worse") {
                CHECK(rc->after.ratio <= rc->before.ratio);
                CHECK(rc->after.swing_drag_ratio <= rc->before.swing_drag_ratio + 0.01);
                CHECK(rc->jerk_mean_ratio <= 1.05);
                CHECK(rc->jerk_p99_ratio <= 1.05);
                // never_worse trades creep for skating frames only: with no fewer, no more creep.
                if (rc->after.ratio >= rc->before.ratio) CHECK(rc->after.sliding_mm <= rc->before.sliding_mm);
                // Real planted feet still roll a few centimetres; pinning them moves the ankle
                // that much at most, and a centimetre or two on average (07_05's planted toes
                // creep at about 0.1 m/s: 17 mm; Bandai 7 mm, games-105 14 mm).
                const AnkleMove moved = ankle_move(clean, clean_out, feet);
                CHECK(moved.mean_mm < 20.0);
                CHECK(moved.max_mm < 100.0);
                CHECK(bone_length_change(clean, clean_out, feet) < 1e-9 / clean.unit.metres_per_unit);
            }
            SECTION("deterministic") {
                Motion again = skating;
                REQUIRE(cleanup_feet(again));
                CHECK(again.frames == cleaned.frames);
            }
        }
    }
}

TEST_CASE("cleanup of synthesized walks adds no jerk and no skate (07_05 at 120 fps, Bandai at 30 fps)", "[cleanup]") {
    for (const Clip& clip : {kClips[0], kClips[1]}) {
        const Motion input = load(clip.path, clip.asf);
        for (Method method : {Method::Patch, Method::Tile}) {
            DYNAMIC_SECTION(clip.path << " " << method_name(method)) {
                SynthesisSettings settings;
                settings.method = method;
                settings.frames = 1200;
                settings.seed = 1;
                Result<SynthesisResult> r = synthesize({input}, settings);
                REQUIRE(r);
                Motion cleaned = r->motion;
                Result<CleanupReport> rep = cleanup_feet(cleaned);
                REQUIRE(rep);
                WARN(clip.path << " " << method_name(method) << ": GMD " << rep->before.ratio << " -> "
                               << rep->after.ratio << ", swing drag " << rep->before.swing_drag_ratio << " -> "
                               << rep->after.swing_drag_ratio << ", jerk x" << rep->jerk_mean_ratio << " / x"
                               << rep->jerk_p99_ratio);
                CHECK(rep->jerk_mean_ratio <= 1.05);
                CHECK(rep->jerk_p99_ratio <= 1.05);
                CHECK(rep->after.ratio <= rep->before.ratio);
                CHECK(rep->after.swing_drag_ratio <= rep->before.swing_drag_ratio + 0.01);
                const Jerk before = measure_jerk(forward_kinematics(r->motion), input.fps, input.unit.metres_per_unit);
                const Jerk after = measure_jerk(forward_kinematics(cleaned), input.fps, input.unit.metres_per_unit);
                CHECK(after.mean_m_s3 / before.mean_m_s3 == Approx(rep->jerk_mean_ratio));
            }
        }
    }
}
