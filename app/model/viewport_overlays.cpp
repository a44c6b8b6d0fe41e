#include "app/model/viewport_overlays.h"

#include <algorithm>
#include <cmath>

#include "core/analysis/contacts.h"
#include "core/root_motion.h"
#include "core/words.h"

namespace motex::app {

namespace {

// How far around a mark the walking direction is measured, seconds each side.
constexpr double kHeadingHalfWindowS = 0.25;
// Displacements shorter than this (metres) give no direction.
constexpr double kStandingStillM = 0.02;

Vec3 up_vector(const Motion& motion) { return motion.up_axis == UpAxis::Z ? Vec3(0.0, 0.0, 1.0) : Vec3(0.0, 1.0, 0.0); }

Vec3 horizontal(const Vec3& v, const Vec3& up) { return v - glm::dot(v, up) * up; }

bool valid_joint(const PoseTrack& poses, int joint) { return joint >= 0 && joint < poses.joint_count(); }

// Mean horizontal position and heel-to-toe direction of one foot over frames first..last.
Footprint footprint_of(const PoseTrack& poses, const FootJoints& foot, FootSide side, int first, int last,
                       const Vec3& up) {
    Footprint print{side, first, last, Vec3(0.0), Vec3(0.0)};
    const bool has_toe = valid_joint(poses, foot.toe) && foot.toe != foot.ankle;
    Vec3 direction(0.0);
    for (int t = first; t <= last; ++t) {
        const Vec3 ankle = poses.at(t, foot.ankle).position;
        const Vec3 toe = has_toe ? poses.at(t, foot.toe).position : ankle;
        print.position += 0.5 * (ankle + toe);
        direction += toe - ankle;
    }
    print.position = horizontal(print.position / double(last - first + 1), up);
    direction = horizontal(direction, up);
    if (glm::length(direction) > 1e-9) print.toe_direction = glm::normalize(direction);
    return print;
}

void add_footprints(const PoseTrack& poses, const FootJoints& foot, FootSide side, const std::vector<bool>& contact,
                    const Vec3& up, std::vector<Footprint>& out) {
    if (!valid_joint(poses, foot.ankle)) return;
    const int frames = std::min(int(contact.size()), poses.frame_count());
    int t = 0;
    while (t < frames) {
        if (!contact[size_t(t)]) {
            ++t;
            continue;
        }
        const int first = t;
        while (t < frames && contact[size_t(t)]) ++t;
        out.push_back(footprint_of(poses, foot, side, first, t - 1, up));
    }
}

// Unit horizontal direction of the root from frame a to frame b, or 0 when it barely moves.
Vec3 heading_between(const Motion& motion, const PoseTrack& poses, int root, int a, int b, const Vec3& up) {
    const Vec3 d = horizontal(poses.at(b, root).position - poses.at(a, root).position, up);
    const double metres = glm::length(d) * motion.unit.metres_per_unit;
    return metres > kStandingStillM ? d / glm::length(d) : Vec3(0.0);
}

}  // namespace

std::vector<Footprint> find_footprints(const Motion& motion, const PoseTrack& poses) {
    std::vector<Footprint> prints;
    if (motion.frame_count() == 0 || poses.frame_count() == 0) return prints;
    const Result<Feet> feet = find_feet(motion.skeleton);
    if (!feet) return prints;
    const FootContacts contacts = detect_contacts(motion, poses, *feet);
    const Vec3 up = up_vector(motion);
    add_footprints(poses, feet->left, FootSide::Left, contacts.left, up, prints);
    add_footprints(poses, feet->right, FootSide::Right, contacts.right, up, prints);
    return prints;
}

int footprint_at(std::span<const Footprint> prints, FootSide side, int frame) {
    for (size_t i = 0; i < prints.size(); ++i)
        if (prints[i].side == side && prints[i].first <= frame && frame <= prints[i].last) return int(i);
    return -1;
}

std::vector<StrideMarkPlace> place_stride_marks(const Motion& motion, const PoseTrack& poses,
                                                std::span<const int> marks) {
    std::vector<StrideMarkPlace> places;
    const int frames = std::min(motion.frame_count(), poses.frame_count());
    const int root = root_motion_joint(motion);
    if (frames == 0 || !valid_joint(poses, root)) return places;
    const Vec3 up = up_vector(motion);
    const Vec3 overall = heading_between(motion, poses, root, 0, frames - 1, up);
    const int half = std::max(1, int(std::lround(kHeadingHalfWindowS * std::max(motion.fps, 1.0))));
    for (const int mark : marks) {
        if (mark < 0 || mark >= frames) continue;
        StrideMarkPlace place;
        place.frame = mark;
        place.position = horizontal(poses.at(mark, root).position, up);
        Vec3 forward =
            heading_between(motion, poses, root, std::max(0, mark - half), std::min(frames - 1, mark + half), up);
        if (forward == Vec3(0.0)) forward = overall;
        if (forward == Vec3(0.0)) forward = Vec3(1.0, 0.0, 0.0);
        place.forward = forward;
        places.push_back(place);
    }
    return places;
}

int stride_at(std::span<const int> marks, int frame) {
    for (size_t i = 0; i + 1 < marks.size(); ++i)
        if (marks[i] <= frame && frame < marks[i + 1]) return int(i);
    return -1;
}

std::vector<int> default_trail_joints(const Motion& motion) {
    std::vector<int> joints;
    if (motion.skeleton.joint_count() == 0) return joints;
    joints.push_back(root_motion_joint(motion));
    if (const Result<Feet> feet = find_feet(motion.skeleton)) {
        for (const FootJoints* foot : {&feet->left, &feet->right}) {
            const int joint = foot->toe >= 0 ? foot->toe : foot->ankle;
            if (joint >= 0 && std::find(joints.begin(), joints.end(), joint) == joints.end()) joints.push_back(joint);
        }
    }
    return joints;
}

TrailSpan trail_span(int frame, int frame_count, double fps, double before_s, double after_s) {
    if (frame_count <= 0) return {};
    const double rate = std::clamp(fps, 1.0, 10000.0);
    const int back = int(std::clamp(std::floor(before_s * rate), 0.0, double(frame_count)));
    const int ahead = int(std::clamp(std::floor(after_s * rate), 0.0, double(frame_count)));
    const int current = std::clamp(frame, 0, frame_count - 1);
    return {std::max(0, current - back), std::min(frame_count - 1, current + ahead)};
}

float trail_fade(int sample, int frame, double fps, double before_s, double after_s) {
    const double rate = std::clamp(fps, 1.0, 10000.0);
    const double dt = double(sample - frame) / rate;  // seconds, negative in the past
    const double reach = dt < 0.0 ? before_s : after_s;
    if (reach <= 0.0) return sample == frame ? 1.0f : 0.0f;
    const double x = std::abs(dt) / reach;
    if (x >= 1.0) return 0.0f;
    return float((1.0 - x) * (1.0 - x));  // quick fade: the recent past reads clearly, the rest is a hint
}

const std::vector<OverlaySwitch>& overlay_switches() {
    static const std::vector<OverlaySwitch> switches{{"trails", "Bone trails", &OverlayOptions::trails},
                                                     {"contacts", "Foot contacts", &OverlayOptions::contacts},
                                                     {"stride-marks", "Stride marks", &OverlayOptions::stride_marks}};
    return switches;
}

const OverlaySwitch* find_overlay_switch(std::string_view name) {
    for (const OverlaySwitch& s : overlay_switches())
        if (s.name == name) return &s;
    return nullptr;
}

std::string overlay_switch_usage() {
    std::string names;
    for (const OverlaySwitch& s : overlay_switches()) names += (names.empty() ? "" : "|") + std::string(s.name);
    return names;
}

std::string overlay_switch_choices() {
    std::vector<std::string_view> names;
    for (const OverlaySwitch& s : overlay_switches()) names.push_back(s.name);
    return or_list(names);
}

}  // namespace motex::app
