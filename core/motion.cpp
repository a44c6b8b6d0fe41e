#include "core/motion.h"

#include <algorithm>
#include <cmath>

#include "core/fk.h"
#include "core/root_motion.h"

namespace motex {

LengthUnit LengthUnit::asf(double length_scale) {
    if (length_scale <= 0.0) length_scale = 1.0;
    const bool cmu = std::abs(length_scale - 0.45) < 1e-9;
    return {cmu ? "cmu" : "asf", 0.0254 / length_scale, false};
}

ColumnInfo Motion::column(int c) const {
    for (int j = 0; j < skeleton.joint_count(); ++j) {
        const Joint& joint = skeleton.joints[j];
        const int local = c - joint.first_column;
        if (local >= 0 && local < static_cast<int>(joint.channels.size())) return {j, joint.channels[local]};
    }
    return {};
}

std::vector<ColumnInfo> Motion::columns() const {
    std::vector<ColumnInfo> out;
    out.reserve(skeleton.channel_count());
    for (int j = 0; j < skeleton.joint_count(); ++j)
        for (ChannelType c : skeleton.joints[j].channels) out.push_back({j, c});
    return out;
}

std::string Motion::column_name(int c) const {
    const ColumnInfo info = column(c);
    return skeleton.joints[info.joint].name + "." + channel_name(info.channel);
}

int Motion::column_of(int joint, ChannelType channel) const {
    const Joint& j = skeleton.joints[joint];
    for (size_t i = 0; i < j.channels.size(); ++i)
        if (j.channels[i] == channel) return j.first_column + static_cast<int>(i);
    return -1;
}

void Motion::unwrap_angles() {
    const std::vector<ColumnInfo> infos = columns();
    for (int c = 0; c < channel_count(); ++c) {
        if (!is_rotation(infos[c].channel)) continue;
        for (int t = 1; t < frame_count(); ++t) frames(t, c) = unwrap_degrees(frames(t, c), frames(t - 1, c));
    }
}

Status Motion::validate() const {
    if (Status valid = skeleton.validate(); !valid) return valid;
    if (channel_count() != skeleton.channel_count())
        return engine_error("frame image has " + std::to_string(channel_count()) + " columns, skeleton has " +
                            std::to_string(skeleton.channel_count()) + " channels");
    if (!(fps > 0.0) || !std::isfinite(fps)) return engine_error("frame rate must be positive");
    if (!frames.allFinite()) return engine_error("frame image holds a non-finite value");
    return Ok{};
}

namespace {

struct UnitCandidate {
    LengthUnit unit;
    double typical_height;  // a 1.7 m person in this unit
};

Vec3 extent_of(const std::vector<Vec3>& points) {
    if (points.empty()) return Vec3(0.0);
    Vec3 lo = points[0], hi = points[0];
    for (const Vec3& p : points) {
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
    return hi - lo;
}

// The joints of the character's body: the travelling joint and everything below it (a
// static root left at the origin, as in the Bandai files, is not part of the body).
std::vector<int> body_joints(const Motion& motion) {
    const int mover = root_motion_joint(motion);
    std::vector<bool> in_body(motion.skeleton.joints.size(), false);
    std::vector<int> out;
    for (int j = 0; j < motion.skeleton.joint_count(); ++j) {
        const int parent = motion.skeleton.joints[j].parent;
        in_body[j] = j == mover || (parent >= 0 && in_body[parent]);
        if (in_body[j]) out.push_back(j);
    }
    return out;
}

// The largest extent of one pose's body over up to 16 frames spread over the clip.
Vec3 posed_extent(const Motion& motion) {
    const int frames = motion.frame_count();
    const int samples = std::min(frames, 16);
    const std::vector<int> body = body_joints(motion);
    std::vector<JointTransform> world(motion.skeleton.joints.size());
    std::vector<Vec3> points(body.size());
    Vec3 extent(0.0);
    for (int i = 0; i < samples; ++i) {
        const int t = samples > 1 ? static_cast<int>((static_cast<long long>(i) * (frames - 1)) / (samples - 1)) : 0;
        world_transforms(motion.skeleton, frame_span(motion.frames, t), world);
        for (size_t k = 0; k < body.size(); ++k) points[k] = world[body[k]].position;
        extent = glm::max(extent, extent_of(points));
    }
    return extent;
}

LengthUnit unit_for_height(double height) {
    if (!(height > 0.0) || !std::isfinite(height)) return {};
    const UnitCandidate candidates[] = {
        {LengthUnit::metres(), 1.7},
        {LengthUnit::centimetres(), 170.0},
        {LengthUnit::inches(), 1.7 / 0.0254},
        {LengthUnit::asf(0.45), 1.7 / (0.0254 / 0.45)},
    };
    const UnitCandidate* best = &candidates[0];
    for (const UnitCandidate& c : candidates)
        if (std::abs(std::log(height / c.typical_height)) < std::abs(std::log(height / best->typical_height)))
            best = &c;
    LengthUnit unit = best->unit;
    unit.detected = true;
    return unit;
}

UpAxis up_axis_for_extent(const Vec3& extent) { return extent.z > 1.5 * extent.y ? UpAxis::Z : UpAxis::Y; }

}  // namespace

LengthUnit detect_unit(const Skeleton& skeleton, UpAxis up) {
    return unit_for_height(extent_of(rest_positions(skeleton))[up == UpAxis::Y ? 1 : 2]);
}

LengthUnit detect_unit(const Motion& motion) {
    if (motion.frame_count() == 0) return detect_unit(motion.skeleton, motion.up_axis);
    return unit_for_height(posed_extent(motion)[motion.up_axis == UpAxis::Y ? 1 : 2]);
}

UpAxis detect_up_axis(const Skeleton& skeleton) { return up_axis_for_extent(extent_of(rest_positions(skeleton))); }

UpAxis detect_up_axis(const Motion& motion) {
    if (motion.frame_count() == 0) return detect_up_axis(motion.skeleton);
    return up_axis_for_extent(posed_extent(motion));
}

}  // namespace motex
