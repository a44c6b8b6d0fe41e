#include "core/synth/cleanup.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/fk.h"
#include "core/ik.h"

namespace motex {

namespace {

struct Interval {
    int begin = 0;  // first frame
    int end = 0;    // one past the last frame
};

// What the cleanup does to one foot: a horizontal shift of the ankle per frame, and in
// contact frames the joint that is pinned and where.
struct FootPlan {
    std::vector<Vec3> shift;        // added to the input ankle position (horizontal)
    std::vector<char> active;       // frame is rewritten
    std::vector<int> pinned_joint;  // ankle or toe in contact frames, -1 elsewhere
    std::vector<Vec3> pin;          // horizontal pin position in contact frames
    int contacts = 0;
};

Vec3 up_vector(UpAxis up) { return up == UpAxis::Z ? Vec3(0.0, 0.0, 1.0) : Vec3(0.0, 1.0, 0.0); }
Vec3 horizontal(const Vec3& v, const Vec3& up) { return v - glm::dot(v, up) * up; }

// Cubic ease: the pin fades with zero velocity at both ends of a blend.
double smooth(double x) {
    x = std::clamp(x, 0.0, 1.0);
    return x * x * (3.0 - 2.0 * x);
}

std::vector<Interval> runs_of(const std::vector<bool>& flags, bool value) {
    std::vector<Interval> out;
    const int n = static_cast<int>(flags.size());
    for (int t = 0; t < n;) {
        if (flags[size_t(t)] != value) {
            ++t;
            continue;
        }
        int end = t;
        while (end < n && flags[size_t(end)] == value) ++end;
        out.push_back({t, end});
        t = end;
    }
    return out;
}

int blend_frame_count(const CleanupParams& params, double fps) {
    if (params.blend_frames >= 0) return params.blend_frames;
    const double frames = std::round(std::clamp(params.blend_seconds, 0.0, 10.0) * fps);
    return static_cast<int>(std::clamp(frames, 1.0, 100000.0));
}

// The ankle is pinned from touchdown until the heel lifts (heel_lift above its lowest point
// so far); from then on the toe holds where the cleaned toe stood at that frame.
void plan_contact(const PoseTrack& poses, const FootJoints& foot, const Interval& contact, const Vec3& up, double heel_lift,
                  LockAnchor anchor, FootPlan& plan) {
    int heel_off = contact.end;
    double lowest = glm::dot(poses.at(contact.begin, foot.ankle).position, up);
    for (int t = contact.begin; t < contact.end && foot.toe >= 0; ++t) {
        const double h = glm::dot(poses.at(t, foot.ankle).position, up);
        lowest = std::min(lowest, h);
        if (h - lowest > heel_lift) {
            heel_off = t;
            break;
        }
    }
    Vec3 ankle_pin = horizontal(poses.at(contact.begin, foot.ankle).position, up);
    if (anchor == LockAnchor::Mean) {
        Vec3 sum(0.0);
        for (int t = contact.begin; t < heel_off; ++t) sum += horizontal(poses.at(t, foot.ankle).position, up);
        ankle_pin = sum / double(heel_off - contact.begin);
    }
    for (int t = contact.begin; t < heel_off; ++t) {
        plan.shift[size_t(t)] = ankle_pin - horizontal(poses.at(t, foot.ankle).position, up);
        plan.pinned_joint[size_t(t)] = foot.ankle;
        plan.pin[size_t(t)] = ankle_pin;
    }
    if (heel_off < contact.end) {
        const Vec3 carried = plan.shift[size_t(heel_off - 1)];
        const Vec3 toe_pin = horizontal(poses.at(heel_off, foot.toe).position, up) + carried;
        for (int t = heel_off; t < contact.end; ++t) {
            plan.shift[size_t(t)] = toe_pin - horizontal(poses.at(t, foot.toe).position, up);
            plan.pinned_joint[size_t(t)] = foot.toe;
            plan.pin[size_t(t)] = toe_pin;
        }
    }
    for (int t = contact.begin; t < contact.end; ++t) plan.active[size_t(t)] = 1;
}

// Fades the shifts at the ends of the contacts around `gap` into it: a short gap is crossed
// in one smooth blend, a long one fades out after the first contact and in before the next.
void plan_gap(const Interval& gap, int frames, int blend, FootPlan& plan) {
    const bool has_before = gap.begin > 0, has_after = gap.end < frames;
    const Vec3 before = has_before ? plan.shift[size_t(gap.begin - 1)] : Vec3(0.0);
    const Vec3 after = has_after ? plan.shift[size_t(gap.end)] : Vec3(0.0);
    const int length = gap.end - gap.begin;
    for (int t = gap.begin; t < gap.end; ++t) {
        Vec3 shift(0.0);
        if (has_before && has_after && length <= 2 * blend) {
            const double w = smooth(double(t - gap.begin + 1) / double(length + 1));
            shift = (1.0 - w) * before + w * after;
        } else {
            if (has_before && t - gap.begin < blend) shift += (1.0 - smooth(double(t - gap.begin + 1) / double(blend + 1))) * before;
            if (has_after && gap.end - 1 - t < blend) shift += (1.0 - smooth(double(gap.end - t) / double(blend + 1))) * after;
        }
        plan.shift[size_t(t)] = shift;
        plan.active[size_t(t)] = glm::dot(shift, shift) > 0.0 ? 1 : 0;
    }
}

FootPlan plan_foot(const Motion& motion, const PoseTrack& poses, const FootJoints& foot, const std::vector<bool>& contact,
                   const CleanupParams& params) {
    const int frames = motion.frame_count();
    FootPlan plan;
    plan.shift.assign(size_t(frames), Vec3(0.0));
    plan.active.assign(size_t(frames), 0);
    plan.pinned_joint.assign(size_t(frames), -1);
    plan.pin.assign(size_t(frames), Vec3(0.0));
    std::vector<bool> in_contact(size_t(frames), false);
    for (int t = 0; t < frames && t < int(contact.size()); ++t) in_contact[size_t(t)] = contact[size_t(t)];
    const std::vector<Interval> contacts = runs_of(in_contact, true);
    if (contacts.empty()) return plan;
    const Vec3 up = up_vector(motion.up_axis);
    const double heel_lift = params.heel_lift_m / motion.unit.metres_per_unit;
    for (const Interval& c : contacts) plan_contact(poses, foot, c, up, heel_lift, params.anchor, plan);
    plan.contacts = static_cast<int>(contacts.size());
    const int blend = blend_frame_count(params, motion.fps);
    for (const Interval& gap : runs_of(in_contact, false)) plan_gap(gap, frames, blend, plan);
    return plan;
}

int rotation_channel_count(const Joint& joint) {
    return static_cast<int>(std::count_if(joint.channels.begin(), joint.channels.end(), is_rotation));
}

int first_rotation_channel(const Joint& joint) {
    for (size_t i = 0; i < joint.channels.size(); ++i)
        if (is_rotation(joint.channels[i])) return static_cast<int>(i);
    return -1;
}

// The joint's rotation channels of row `hint_row`, as angles in rotation-order sequence.
Vec3 euler_of_row(const Joint& joint, const FrameImage& frames, int hint_row) {
    Vec3 angles(0.0);
    for (size_t i = 0; i < joint.channels.size(); ++i) {
        if (!is_rotation(joint.channels[i])) continue;
        for (int k = 0; k < 3; ++k)
            if (joint.rotation_order.axes[k] == channel_axis(joint.channels[i]))
                angles[k] = frames(hint_row, joint.first_column + Eigen::Index(i));
    }
    return angles;
}

// Writes `local` (the joint's rotation relative to its parent) into the joint's rotation
// channels at row t, as the Euler angles nearest those of `hint_row` (continuity). A joint
// with fewer than three rotation channels keeps the nearest angles it has.
void write_local_rotation(const Joint& joint, const Quat& local, FrameImage& frames, int t, int hint_row) {
    const Quat in_axis_frame = glm::conjugate(joint.axis) * local * joint.axis;
    const Vec3 angles = quat_to_euler(joint.rotation_order, in_axis_frame, euler_of_row(joint, frames, hint_row));
    for (size_t i = 0; i < joint.channels.size(); ++i) {
        if (!is_rotation(joint.channels[i])) continue;
        for (int k = 0; k < 3; ++k)
            if (joint.rotation_order.axes[k] == channel_axis(joint.channels[i]))
                frames(t, joint.first_column + Eigen::Index(i)) = angles[k];
    }
}

// The knee's hinge in world space: its one rotation axis when it has one (ASF tibia),
// otherwise the normal of the plane of thigh and shin (the last good one on a straight leg).
Vec3 hinge_axis(const Joint& knee, const std::span<const JointTransform> pose, const FootJoints& foot, Vec3& last_normal) {
    const Quat& hip_rotation = pose[size_t(foot.hip)].rotation;
    if (rotation_channel_count(knee) == 1) {
        const Axis a = channel_axis(knee.channels[size_t(first_rotation_channel(knee))]);
        return hip_rotation * (knee.axis * axis_vector(a));
    }
    const Vec3 thigh = pose[size_t(foot.knee)].position - pose[size_t(foot.hip)].position;
    const Vec3 shin = pose[size_t(foot.ankle)].position - pose[size_t(foot.knee)].position;
    const Vec3 normal = glm::cross(thigh, shin);
    if (glm::length(normal) > 1e-3 * glm::length(thigh) * glm::length(shin)) last_normal = glm::normalize(normal);
    if (glm::dot(last_normal, last_normal) == 0.0) last_normal = hip_rotation * Vec3(1.0, 0.0, 0.0);
    return last_normal;
}

// Where the ankle goes: the pinned horizontal position, lifted (never lowered) just enough
// that the leg need not lock straight. Beyond the larger of the input's reach and
// kSoftReach of the longest reach, the distance eases towards the longest reach (soft IK),
// so the knee neither snaps straight nor leaves the pin short: the heel rises by millimetres.
constexpr double kSoftReach = 0.97;
Vec3 reachable_target(const Vec3& hip, const Vec3& ankle, const Vec3& wanted, double max_reach, const Vec3& up) {
    const double limit = std::min(std::max(glm::length(ankle - hip), kSoftReach * max_reach), max_reach);
    const double d = glm::length(wanted - hip);
    if (d <= limit) return wanted;
    const double span = max_reach - limit;
    const double eased = span > 0.0 ? limit + span * (1.0 - std::exp(-(d - limit) / span)) : limit;
    const Vec3 offset = wanted - hip;
    const Vec3 across = offset - glm::dot(offset, up) * up;
    const double across_sq = glm::dot(across, across);
    // No height reaches (the pin is too far out) or the ankle is above the hip: IK leaves it short.
    if (across_sq >= eased * eased || glm::dot(offset, up) >= 0.0) return wanted;
    return hip + across - std::sqrt(eased * eased - across_sq) * up;
}

// Leg IK at every active frame of `plan`, from the input poses (the pelvis never moves).
void apply_plan(const PoseTrack& poses, const FootJoints& foot, const FootPlan& plan, bool keep_orientation, Motion& motion,
                FootCleanup& report) {
    const Skeleton& skeleton = motion.skeleton;
    const Joint& hip = skeleton.joints[size_t(foot.hip)];
    const Joint& knee = skeleton.joints[size_t(foot.knee)];
    const Joint& ankle = skeleton.joints[size_t(foot.ankle)];
    const bool hinge = rotation_channel_count(knee) == 1;
    const bool write_ankle = keep_orientation && ankle.has_rotation_channels();
    const Vec3 up = up_vector(motion.up_axis);
    Vec3 last_normal(0.0);
    for (int t = 0; t < motion.frame_count(); ++t) {
        const std::span<const JointTransform> pose = poses.frame(t);
        const Vec3 axis = hinge_axis(knee, pose, foot, last_normal);
        if (!plan.active[size_t(t)]) continue;
        const JointTransform &h = pose[size_t(foot.hip)], &k = pose[size_t(foot.knee)], &a = pose[size_t(foot.ankle)];
        const Quat parent = hip.parent >= 0 ? pose[size_t(hip.parent)].rotation : Quat(1.0, 0.0, 0.0, 0.0);
        const double reach = two_bone_max_reach(h.position, k.position, a.position, axis);
        const Vec3 target = reachable_target(h.position, a.position, a.position + plan.shift[size_t(t)], reach, up);
        const TwoBoneSolution ik = solve_two_bone_ik(h.position, k.position, a.position, target, axis);
        if (!ik.reached) ++report.unreachable_frames;
        const Quat bend = glm::angleAxis(ik.bend, glm::normalize(axis));
        const Quat hip_world = ik.swing * h.rotation;
        const Quat knee_world = ik.swing * bend * k.rotation;
        const int hint = t > 0 && plan.active[size_t(t - 1)] ? t - 1 : t;
        write_local_rotation(hip, glm::conjugate(parent) * hip_world, motion.frames, t, hint);
        if (hinge) {
            motion.frames(t, knee.first_column + first_rotation_channel(knee)) += degrees(ik.bend);
        } else {
            write_local_rotation(knee, glm::conjugate(hip_world) * knee_world, motion.frames, t, hint);
        }
        if (write_ankle) write_local_rotation(ankle, glm::conjugate(knee_world) * a.rotation, motion.frames, t, hint);
        ++report.frames_changed;
    }
    report.contacts_locked = plan.contacts;
}

double max_pin_error_mm(const Motion& motion, const PoseTrack& poses, const FootPlan& plan) {
    const Vec3 up = up_vector(motion.up_axis);
    double worst = 0.0;
    for (int t = 0; t < motion.frame_count(); ++t) {
        const int j = plan.pinned_joint[size_t(t)];
        if (j < 0) continue;
        worst = std::max(worst, glm::length(horizontal(poses.at(t, j).position, up) - plan.pin[size_t(t)]));
    }
    return worst * motion.unit.metres_per_unit * 1000.0;
}

std::string check_leg(const Skeleton& skeleton, const FootJoints& foot, const char* side) {
    const std::string where = std::string(" above the ") + side + " ankle";
    if (foot.ankle < 0 || foot.ankle >= skeleton.joint_count()) return std::string("expected a ") + side + " ankle joint";
    if (foot.knee < 0 || foot.hip < 0) return "expected a knee and a hip" + where;
    if (skeleton.joints[size_t(foot.ankle)].parent != foot.knee || skeleton.joints[size_t(foot.knee)].parent != foot.hip)
        return "expected the knee to be the ankle's parent and the hip the knee's" + where;
    if (!skeleton.joints[size_t(foot.hip)].has_rotation_channels() || !skeleton.joints[size_t(foot.knee)].has_rotation_channels())
        return "expected rotation channels on the hip and knee" + where;
    return {};
}

void restore_leg(const Motion& original, const FootJoints& foot, Motion& motion) {
    for (int j : {foot.hip, foot.knee, foot.ankle}) {
        const Joint& joint = motion.skeleton.joints[size_t(j)];
        const Eigen::Index n = Eigen::Index(joint.channels.size());
        motion.frames.middleCols(joint.first_column, n) = original.frames.middleCols(joint.first_column, n);
    }
}

bool worse(double after, double before) { return after > before + 1e-9; }

}  // namespace

namespace {

// The metric's skating steps are planted frames too: a foot that slides fast enough to count
// as skating is exactly what the detector's speed threshold leaves out. Step t-1 -> t pins
// both of its frames.
FootContacts with_skating_steps(FootContacts contacts, const SkatingSteps& skating) {
    const auto merge = [](std::vector<bool>& contact, const std::vector<bool>& steps) {
        for (std::size_t t = 0; t < steps.size() && t + 1 < contact.size(); ++t)
            if (steps[t]) contact[t] = contact[t + 1] = true;
    };
    merge(contacts.left, skating.left);
    merge(contacts.right, skating.right);
    return contacts;
}

}  // namespace

Result<CleanupReport> cleanup_feet(Motion& motion, const CleanupParams& params) {
    if (motion.frame_count() == 0) return make_error("", "expected a motion with at least one frame");
    if (!(motion.fps > 0.0) || !std::isfinite(motion.fps)) return make_error("", "expected a positive frame rate");
    if (!(motion.unit.metres_per_unit > 0.0) || !std::isfinite(motion.unit.metres_per_unit))
        return make_error("", "expected a positive length unit");
    if (const std::string problem = motion.validate(); !problem.empty()) return make_error("", "expected a valid motion: " + problem);
    Result<Feet> feet = find_feet(motion.skeleton, params.feet);
    if (!feet) return feet.error();
    for (const auto& [foot, side] : {std::pair{feet->left, "left"}, std::pair{feet->right, "right"}})
        if (const std::string problem = check_leg(motion.skeleton, foot, side); !problem.empty()) return make_error("", problem);

    const Motion original = motion;
    const PoseTrack poses = forward_kinematics(original);
    const FootContacts contacts = with_skating_steps(detect_contacts(original, poses, *feet, params.contacts),
                                                     skating_steps(original, poses, *feet, params.skate));
    CleanupReport report;
    report.before = measure_foot_skate(original, poses, *feet, params.skate);

    const FootPlan left = plan_foot(original, poses, feet->left, contacts.left, params);
    const FootPlan right = plan_foot(original, poses, feet->right, contacts.right, params);
    apply_plan(poses, feet->left, left, params.keep_foot_orientation, motion, report.left);
    apply_plan(poses, feet->right, right, params.keep_foot_orientation, motion, report.right);

    PoseTrack cleaned = forward_kinematics(motion);
    report.after = measure_foot_skate(motion, cleaned, *feet, params.skate);
    if (params.never_worse) {
        report.left.reverted = worse(report.after.left_ratio, report.before.left_ratio) ||
                               worse(report.after.left_sliding_mm, report.before.left_sliding_mm);
        report.right.reverted = worse(report.after.right_ratio, report.before.right_ratio) ||
                                worse(report.after.right_sliding_mm, report.before.right_sliding_mm);
        if (report.left.reverted) restore_leg(original, feet->left, motion);
        if (report.right.reverted) restore_leg(original, feet->right, motion);
        if (report.left.reverted || report.right.reverted) {
            cleaned = forward_kinematics(motion);
            report.after = measure_foot_skate(motion, cleaned, *feet, params.skate);
        }
        if (worse(report.after.ratio, report.before.ratio) || worse(report.after.sliding_mm, report.before.sliding_mm)) {
            restore_leg(original, feet->left, motion);
            restore_leg(original, feet->right, motion);
            report.left.reverted = report.right.reverted = true;
            cleaned = poses;
            report.after = report.before;
        }
    }
    report.left.max_pin_error_mm = report.left.reverted ? 0.0 : max_pin_error_mm(motion, cleaned, left);
    report.right.max_pin_error_mm = report.right.reverted ? 0.0 : max_pin_error_mm(motion, cleaned, right);
    return report;
}

}  // namespace motex
