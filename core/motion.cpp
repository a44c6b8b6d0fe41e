#include "core/motion.h"

#include <algorithm>
#include <cmath>

#include "core/fk.h"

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

std::string Motion::validate() const {
    if (std::string s = skeleton.validate(); !s.empty()) return s;
    if (channel_count() != skeleton.channel_count())
        return "frame image has " + std::to_string(channel_count()) + " columns, skeleton has " +
               std::to_string(skeleton.channel_count()) + " channels";
    if (!(fps > 0.0) || !std::isfinite(fps)) return "frame rate must be positive";
    if (!frames.allFinite()) return "frame image holds a non-finite value";
    return {};
}

namespace {

struct UnitCandidate {
    LengthUnit unit;
    double typical_height;  // a 1.7 m person in this unit
};

}  // namespace

LengthUnit detect_unit(const Skeleton& skeleton, UpAxis up) {
    const std::vector<Vec3> rest = rest_positions(skeleton);
    if (rest.empty()) return {};
    const int axis = up == UpAxis::Y ? 1 : 2;
    double lo = rest[0][axis], hi = rest[0][axis];
    for (const Vec3& p : rest) {
        lo = std::min(lo, p[axis]);
        hi = std::max(hi, p[axis]);
    }
    const double height = hi - lo;
    if (!(height > 0.0)) return {};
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

UpAxis detect_up_axis(const Skeleton& skeleton) {
    const std::vector<Vec3> rest = rest_positions(skeleton);
    if (rest.empty()) return UpAxis::Y;
    Vec3 lo = rest[0], hi = rest[0];
    for (const Vec3& p : rest) {
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
    const Vec3 extent = hi - lo;
    return extent.z > 1.5 * extent.y ? UpAxis::Z : UpAxis::Y;
}

}  // namespace motex
