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

// Which frames of one foot are planted, and at which steps t -> t+1 the pin holds the joint
// the skate metric watches rather than the ankle-then-toe of a normal stance. Both have one
// flag per frame of the motion.
struct FootPins {
    std::vector<bool> planted;
    std::vector<bool> lowest_pin;
};

FootPins pins_from_contacts(std::vector<bool> contacts, int frames) {
    contacts.resize(size_t(frames), false);
    return {std::move(contacts), std::vector<bool>(size_t(frames), false)};
}

Vec3 up_vector(UpAxis up) { return up == UpAxis::Z ? Vec3(0.0, 0.0, 1.0) : Vec3(0.0, 1.0, 0.0); }
Vec3 horizontal(const Vec3& v, const Vec3& up) { return v - glm::dot(v, up) * up; }

// Quintic ease: the pin fades with zero velocity and acceleration at both ends of a blend, so
// the blend adds no step in acceleration (the cubic's) for jerk to see.
double smooth(double x) {
    x = std::clamp(x, 0.0, 1.0);
    return x * x * x * (x * (6.0 * x - 15.0) + 10.0);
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

// Frame of `contact` at which the heel lifts (the ankle heel_lift above its lowest point so
// far), or its end.
int heel_off_frame(const PoseTrack& poses, const FootJoints& foot, const Interval& contact, const Vec3& up,
                   double heel_lift) {
    double lowest = glm::dot(poses.at(contact.begin, foot.ankle).position, up);
    for (int t = contact.begin; t < contact.end; ++t) {
        const double h = glm::dot(poses.at(t, foot.ankle).position, up);
        lowest = std::min(lowest, h);
        if (h - lowest > heel_lift) return t;
    }
    return contact.end;
}

int lower_joint(const PoseTrack& poses, const FootJoints& foot, int t, const Vec3& up) {
    return glm::dot(poses.at(t, foot.toe).position, up) < glm::dot(poses.at(t, foot.ankle).position, up) ? foot.toe
                                                                                                         : foot.ankle;
}

// Which joint holds the pin at each frame of `contact`: the ankle from touchdown until the
// heel lifts, then the toe. A step t -> t+1 marked in `lowest_pin` holds the joint the skate
// metric watches there instead (the lower of the two at t+1) at both of its frames.
std::vector<int> pinned_joints(const PoseTrack& poses, const FootJoints& foot, const Interval& contact, const Vec3& up,
                               double heel_lift, const std::vector<bool>& lowest_pin, bool pin_toes) {
    const bool toes = pin_toes && foot.toe >= 0;
    const int heel_off = toes ? heel_off_frame(poses, foot, contact, up, heel_lift) : contact.end;
    std::vector<int> joints(size_t(contact.end - contact.begin));
    for (int t = contact.begin; t < contact.end; ++t)
        joints[size_t(t - contact.begin)] = t < heel_off ? foot.ankle : foot.toe;
    for (int t = contact.begin; toes && t + 1 < contact.end; ++t)
        if (lowest_pin[size_t(t)])
            joints[size_t(t - contact.begin)] = joints[size_t(t + 1 - contact.begin)] =
                lower_joint(poses, foot, t + 1, up);
    return joints;
}

// Pins one contact: each run of frames on one joint holds it at one place. The first run
// holds it at its anchor (the mean, or where it landed); a later run where the joint stood
// with the shift the frame before it carried, so that the foot does not jump.
void plan_contact(const PoseTrack& poses, const FootJoints& foot, const Interval& contact, const Vec3& up,
                  double heel_lift, const std::vector<bool>& lowest_pin, bool pin_toes, LockAnchor anchor,
                  FootPlan& plan) {
    const std::vector<int> joints = pinned_joints(poses, foot, contact, up, heel_lift, lowest_pin, pin_toes);
    for (int begin = contact.begin; begin < contact.end;) {
        const int joint = joints[size_t(begin - contact.begin)];
        int end = begin;
        while (end < contact.end && joints[size_t(end - contact.begin)] == joint) ++end;
        Vec3 pin = horizontal(poses.at(begin, joint).position, up);
        if (begin > contact.begin) {
            pin += plan.shift[size_t(begin - 1)];
        } else if (anchor == LockAnchor::Mean) {
            Vec3 sum(0.0);
            for (int t = begin; t < end; ++t) sum += horizontal(poses.at(t, joint).position, up);
            pin = sum / double(end - begin);
        }
        for (int t = begin; t < end; ++t) {
            plan.shift[size_t(t)] = pin - horizontal(poses.at(t, joint).position, up);
            plan.pinned_joint[size_t(t)] = joint;
            plan.pin[size_t(t)] = pin;
            plan.active[size_t(t)] = 1;
        }
        begin = end;
    }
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
            if (has_before && t - gap.begin < blend)
                shift += (1.0 - smooth(double(t - gap.begin + 1) / double(blend + 1))) * before;
            if (has_after && gap.end - 1 - t < blend)
                shift += (1.0 - smooth(double(gap.end - t) / double(blend + 1))) * after;
        }
        plan.shift[size_t(t)] = shift;
        plan.active[size_t(t)] = glm::dot(shift, shift) > 0.0 ? 1 : 0;
    }
}

// A Gaussian of `sigma_frames` (3 sigma wide), normalized; empty below a frame.
std::vector<double> gaussian_kernel(double sigma_frames) {
    const int radius = static_cast<int>(std::ceil(3.0 * sigma_frames));
    if (!(sigma_frames > 0.0) || radius < 1) return {};
    std::vector<double> kernel(size_t(2 * radius + 1));
    double total = 0.0;
    for (int k = -radius; k <= radius; ++k)
        total += kernel[size_t(k + radius)] = std::exp(-0.5 * double(k * k) / (sigma_frames * sigma_frames));
    for (double& w : kernel) w /= total;
    return kernel;
}

// Low-passes what the cleanup changed in the leg channels of `feet` (the difference from
// `original`, wrapped to a half turn), ends clamped. Whatever the pins, blends and IK add
// faster than the kernel (a corner where a pin starts, ends or passes from heel to toe, the
// soft IK's lift on a straight leg) is taken out, so the result is no jerkier than its input
// there; a pin held for longer than the kernel keeps its place to a few millimetres.
void low_pass_leg_changes(const Motion& original, const Feet& feet, double sigma_frames, Motion& motion) {
    const std::vector<double> kernel = gaussian_kernel(sigma_frames);
    const int n = motion.frame_count(), radius = static_cast<int>(kernel.size()) / 2;
    if (kernel.empty() || n < 2) return;
    std::vector<double> change(static_cast<size_t>(n));
    for (const FootJoints& foot : {feet.left, feet.right}) {
        for (int j : {foot.hip, foot.knee, foot.ankle}) {
            const Joint& joint = motion.skeleton.joints[size_t(j)];
            for (size_t c = 0; c < joint.channels.size(); ++c) {
                if (!is_rotation(joint.channels[c])) continue;
                const Eigen::Index col = joint.first_column + Eigen::Index(c);
                for (int t = 0; t < n; ++t)
                    change[size_t(t)] = std::remainder(motion.frames(t, col) - original.frames(t, col), 360.0);
                for (int t = 0; t < n; ++t) {
                    double sum = 0.0;
                    for (int k = -radius; k <= radius; ++k)
                        sum += kernel[size_t(k + radius)] * change[size_t(std::clamp(t + k, 0, n - 1))];
                    motion.frames(t, col) = original.frames(t, col) + sum;
                }
            }
        }
    }
}

FootPlan plan_foot(const Motion& motion, const PoseTrack& poses, const FootJoints& foot, const FootPins& pins,
                   const CleanupParams& params) {
    const int frames = motion.frame_count();
    FootPlan plan;
    plan.shift.assign(size_t(frames), Vec3(0.0));
    plan.active.assign(size_t(frames), 0);
    plan.pinned_joint.assign(size_t(frames), -1);
    plan.pin.assign(size_t(frames), Vec3(0.0));
    const std::vector<Interval> contacts = runs_of(pins.planted, true);
    if (contacts.empty()) return plan;
    const Vec3 up = up_vector(motion.up_axis);
    const double heel_lift = params.heel_lift_m / motion.unit.metres_per_unit;
    for (const Interval& c : contacts)
        plan_contact(poses, foot, c, up, heel_lift, pins.lowest_pin, params.pin_toes, params.anchor, plan);
    plan.contacts = static_cast<int>(contacts.size());
    const int blend = blend_frame_count(params, motion.fps);
    for (const Interval& gap : runs_of(pins.planted, false)) plan_gap(gap, frames, blend, plan);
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
Vec3 hinge_axis(const Joint& knee, const std::span<const JointTransform> pose, const FootJoints& foot,
                Vec3& last_normal) {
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
void apply_plan(const PoseTrack& poses, const FootJoints& foot, const FootPlan& plan, bool keep_orientation,
                Motion& motion, FootCleanup& report) {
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

Status check_leg(const Skeleton& skeleton, const FootJoints& foot, const char* side) {
    const std::string where = std::string(" above the ") + side + " ankle";
    if (foot.ankle < 0 || foot.ankle >= skeleton.joint_count())
        return engine_error(std::string("expected a ") + side + " ankle joint");
    if (foot.knee < 0 || foot.hip < 0) return engine_error("expected a knee and a hip" + where);
    if (skeleton.joints[size_t(foot.ankle)].parent != foot.knee ||
        skeleton.joints[size_t(foot.knee)].parent != foot.hip)
        return engine_error("expected the knee to be the ankle's parent and the hip the knee's" + where);
    if (!skeleton.joints[size_t(foot.hip)].has_rotation_channels() ||
        !skeleton.joints[size_t(foot.knee)].has_rotation_channels())
        return engine_error("expected rotation channels on the hip and knee" + where);
    return Ok{};
}

void restore_leg(const Motion& original, const FootJoints& foot, Motion& motion) {
    for (int j : {foot.hip, foot.knee, foot.ankle}) {
        const Joint& joint = motion.skeleton.joints[size_t(j)];
        const Eigen::Index n = Eigen::Index(joint.channels.size());
        motion.frames.middleCols(joint.first_column, n) = original.frames.middleCols(joint.first_column, n);
    }
}

// The skate ratio decides (it counts what a viewer sees slide); sliding, the creep below the
// skate speed, decides only between equal ratios: pinning a foot can add a few millimetres
// of creep in the blends while it removes every skating frame.
bool worse(double ratio_after, double ratio_before, double sliding_after, double sliding_before) {
    constexpr double kTie = 1e-9;
    if (ratio_after > ratio_before + kTie) return true;
    return ratio_after >= ratio_before - kTie && sliding_after > sliding_before + kTie;
}

}  // namespace

namespace {

// Pins each step t -> t+1 of `skating` and the `reach` steps either side of it, which the
// metric's box filter counts with it. Outside a contact a step becomes planted; a step that
// skates although planted (a toe swinging along the floor round the pinned ankle) holds its
// lower joint, once `escalate`. Returns whether anything changed.
bool pin_skating_steps(FootPins& pins, const std::vector<bool>& skating, int reach, bool escalate) {
    bool changed = false;
    const int steps = static_cast<int>(std::min(skating.size(), pins.planted.size() - 1));
    const auto pin_step = [&](int t) {
        if (!pins.planted[size_t(t)] || !pins.planted[size_t(t + 1)]) {
            pins.planted[size_t(t)] = pins.planted[size_t(t + 1)] = true;
            changed = true;
        } else if (escalate && !pins.lowest_pin[size_t(t)]) {
            pins.lowest_pin[size_t(t)] = true;
            changed = true;
        }
    };
    for (int flagged = 0; flagged < steps; ++flagged)
        if (skating[size_t(flagged)])
            for (int t = std::max(0, flagged - reach); t <= std::min(steps - 1, flagged + reach); ++t) pin_step(t);
    return changed;
}

// The metric's skating steps are planted frames too: a foot that slides fast enough to count
// as skating is exactly what the detector's speed threshold leaves out. A synthesized seam
// can also pop a foot along the floor in a frame the detector left to the swing, or swing a
// toe round the pinned heel; once the pins around it are in, the result's own skating shows
// where. Each round pins those steps too and plans again from the input, until none is new.
constexpr int kCleanupRounds = 4;
// Attempts of the jerk guard: exact pins, then a low-pass of the leg changes doubled each time.
constexpr int kJerkAttempts = 4;
// The passes over the whole motion a RunControl steps through: the input's analysis, per round
// the two feet and the check of the result, the final measure. Most cleanups take the guard's
// first attempt; a further attempt's passes hold the progress just below the end.
constexpr int kCleanupPasses = 2 + 3 * kCleanupRounds;

// The steps a pin fixes: the refined variant's skating, which leaves a swing foot dragged past
// a standing one (stepping) to move: pinning a swing foot would stop the step.
SkatingSteps steps_to_pin(const Motion& motion, const PoseTrack& poses, const Feet& feet, const SkateParams& params) {
    return refined_skating_steps(motion, poses, feet, params);
}

struct CleanupRun {
    const Motion& original;
    const PoseTrack& poses;
    const Feet& feet;
    const CleanupParams& params;
    FootPins left_pins, right_pins;  // the input's contacts and refined skating steps
};

struct Pinned {
    FootPlan left, right;
    PoseTrack cleaned;
    FootCleanup left_report, right_report;
};

// Plans and applies both feet from the input, round after round pinning what the result
// still skates, at one low-pass of the shifts. False when `next_pass` says stop.
template <class NextPass>
bool pin_feet(const CleanupRun& run, double smoothing_seconds, Motion& motion, Pinned& out, NextPass&& next_pass) {
    FootPins left_pins = run.left_pins, right_pins = run.right_pins;
    for (int round = 0; round < kCleanupRounds; ++round) {
        motion.frames = run.original.frames;
        out.left_report = out.right_report = FootCleanup{};
        out.left = plan_foot(run.original, run.poses, run.feet.left, left_pins, run.params);
        apply_plan(run.poses, run.feet.left, out.left, run.params.keep_foot_orientation, motion, out.left_report);
        if (!next_pass()) return false;
        out.right = plan_foot(run.original, run.poses, run.feet.right, right_pins, run.params);
        apply_plan(run.poses, run.feet.right, out.right, run.params.keep_foot_orientation, motion, out.right_report);
        low_pass_leg_changes(run.original, run.feet, smoothing_seconds * run.original.fps, motion);
        if (!next_pass()) return false;
        out.cleaned = forward_kinematics(motion);
        const SkatingSteps left_over = steps_to_pin(motion, out.cleaned, run.feet, run.params.skate);
        const int reach = run.params.skate.box_filter_frames / 2;
        const bool changed_left = pin_skating_steps(left_pins, left_over.left, reach, run.params.pin_toes);
        const bool changed_right = pin_skating_steps(right_pins, left_over.right, reach, run.params.pin_toes);
        if (!next_pass()) return false;
        if (!changed_left && !changed_right) break;
    }
    return true;
}

bool jerk_within(const Jerk& after, const Jerk& before, double max_ratio) {
    return after.mean_m_s3 <= max_ratio * before.mean_m_s3 && after.p99_m_s3 <= max_ratio * before.p99_m_s3;
}

}  // namespace

Result<CleanupReport> cleanup_feet(Motion& motion, const CleanupParams& params, RunControl* control) {
    if (motion.frame_count() == 0) return make_error("", "expected a motion with at least one frame");
    if (!(motion.fps > 0.0) || !std::isfinite(motion.fps)) return make_error("", "expected a positive frame rate");
    if (!(motion.unit.metres_per_unit > 0.0) || !std::isfinite(motion.unit.metres_per_unit))
        return make_error("", "expected a positive length unit");
    if (Status valid = motion.validate(); !valid)
        return make_error("", "expected a valid motion: " + valid.error().message);
    Result<Feet> feet = find_feet(motion.skeleton, params.feet);
    if (!feet) return feet.error();
    for (const auto& [foot, side] : {std::pair{feet->left, "left"}, std::pair{feet->right, "right"}})
        if (Status ok = check_leg(motion.skeleton, foot, side); !ok) return ok.error();

    const Motion original = motion;
    int passes = 0;
    // Whether to go on after one more pass; a cancelled cleanup leaves `motion` untouched.
    const auto next_pass = [&] {
        if (!control || control->step(std::min(++passes, kCleanupPasses - 1), kCleanupPasses)) return true;
        motion.frames = original.frames;
        return false;
    };
    const PoseTrack poses = forward_kinematics(original);
    const FootContacts contacts = detect_contacts(original, poses, *feet, params.contacts);
    const SkatingSteps input_skating = steps_to_pin(original, poses, *feet, params.skate);
    CleanupRun run{original,
                   poses,
                   *feet,
                   params,
                   pins_from_contacts(contacts.left, original.frame_count()),
                   pins_from_contacts(contacts.right, original.frame_count())};
    pin_skating_steps(run.left_pins, input_skating.left, 0, false);
    pin_skating_steps(run.right_pins, input_skating.right, 0, false);
    CleanupReport report;
    report.before = measure_foot_skate(original, poses, *feet, params.skate);
    const Jerk jerk_before = measure_jerk(poses, original.fps, original.unit.metres_per_unit);
    if (!next_pass()) return cancelled_error();

    // The jerk guard: pins whose blends raise jerk beyond max_jerk_ratio are low-passed more.
    Pinned pinned;
    bool smooth_enough = false;
    // Exact pins first (a jittery walk's pins take jitter out and lower jerk), then the low-pass
    // of smoothing_seconds, doubled on each further attempt, until one keeps jerk within bounds
    // and leaves the GMD skate no worse.
    double smoothing_used = 0.0;
    for (int attempt = 0; attempt < kJerkAttempts && !smooth_enough; ++attempt) {
        smoothing_used =
            attempt == 0 ? 0.0 : std::max(params.smoothing_seconds, 0.5 / original.fps) * (1 << (attempt - 1));
        if (!pin_feet(run, smoothing_used, motion, pinned, next_pass)) return cancelled_error();
        const FootSkate attempt_skate = measure_foot_skate(motion, pinned.cleaned, *feet, params.skate);
        smooth_enough =
            jerk_within(measure_jerk(pinned.cleaned, original.fps, original.unit.metres_per_unit), jerk_before,
                        params.max_jerk_ratio) &&
            !worse(attempt_skate.ratio, report.before.ratio, attempt_skate.sliding_mm, report.before.sliding_mm);
    }
    report.left = pinned.left_report;
    report.right = pinned.right_report;
    PoseTrack& cleaned = pinned.cleaned;
    report.after = measure_foot_skate(motion, cleaned, *feet, params.skate);
    if (params.never_worse) {
        report.left.reverted = worse(report.after.left_ratio, report.before.left_ratio, report.after.left_sliding_mm,
                                     report.before.left_sliding_mm);
        report.right.reverted = worse(report.after.right_ratio, report.before.right_ratio,
                                      report.after.right_sliding_mm, report.before.right_sliding_mm);
        if (report.left.reverted) restore_leg(original, feet->left, motion);
        if (report.right.reverted) restore_leg(original, feet->right, motion);
        if (report.left.reverted || report.right.reverted) {
            cleaned = forward_kinematics(motion);
            report.after = measure_foot_skate(motion, cleaned, *feet, params.skate);
        }
        const bool jerkier = !jerk_within(measure_jerk(cleaned, original.fps, original.unit.metres_per_unit),
                                          jerk_before, params.max_jerk_ratio);
        if (jerkier ||
            worse(report.after.ratio, report.before.ratio, report.after.sliding_mm, report.before.sliding_mm)) {
            restore_leg(original, feet->left, motion);
            restore_leg(original, feet->right, motion);
            report.left.reverted = report.right.reverted = true;
            cleaned = poses;
            report.after = report.before;
        }
    }
    const Jerk jerk_after = measure_jerk(cleaned, original.fps, original.unit.metres_per_unit);
    report.jerk_mean_ratio = jerk_before.mean_m_s3 > 0.0 ? jerk_after.mean_m_s3 / jerk_before.mean_m_s3 : 1.0;
    report.jerk_p99_ratio = jerk_before.p99_m_s3 > 0.0 ? jerk_after.p99_m_s3 / jerk_before.p99_m_s3 : 1.0;
    report.smoothing_seconds = report.left.reverted && report.right.reverted ? 0.0 : smoothing_used;
    report.left.max_pin_error_mm = report.left.reverted ? 0.0 : max_pin_error_mm(motion, cleaned, pinned.left);
    report.right.max_pin_error_mm = report.right.reverted ? 0.0 : max_pin_error_mm(motion, cleaned, pinned.right);
    if (control && !control->step(kCleanupPasses, kCleanupPasses)) {
        motion.frames = original.frames;
        return cancelled_error();
    }
    return report;
}

}  // namespace motex
