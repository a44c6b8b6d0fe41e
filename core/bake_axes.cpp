#include "core/bake_axes.h"

#include <cmath>
#include <span>
#include <vector>

#include "core/fk.h"

namespace motex {

bool is_identity_rotation(const Quat& q) {
    // |xyz| = |sin(angle / 2)|; compare against the norm so unnormalized input works too.
    const double vector_part = std::sqrt(q.x * q.x + q.y * q.y + q.z * q.z);
    const double norm = std::sqrt(q.w * q.w + vector_part * vector_part);
    return norm > 0.0 && vector_part <= 0.5e-12 * norm;
}

namespace {

ChannelType rotation_channel(Axis axis) {
    return static_cast<ChannelType>(static_cast<int>(ChannelType::Xrotation) + static_cast<int>(axis));
}

int rotation_channel_count(const Joint& joint) {
    int n = 0;
    for (ChannelType c : joint.channels) n += is_rotation(c) ? 1 : 0;
    return n;
}

bool needs_baking(const Joint& joint) { return !joint.is_end_site && !is_identity_rotation(joint.axis); }

// The baked joint's shape: positions kept, then three rotations in order sequence.
Joint baked_joint(const Joint& joint) {
    Joint out = joint;
    if (rotation_channel_count(joint) != 3) out.rotation_order = RotationOrder{{Axis::Z, Axis::Y, Axis::X}};
    out.channels.clear();
    for (ChannelType c : joint.channels)
        if (is_position(c)) out.channels.push_back(c);
    for (Axis a : out.rotation_order.axes) out.channels.push_back(rotation_channel(a));
    out.axis = Quat(1.0, 0.0, 0.0, 0.0);
    out.limits.clear();
    return out;
}

}  // namespace

Motion bake_joint_axes(const Motion& motion) {
    Motion out;
    out.fps = motion.fps;
    out.unit = motion.unit;
    out.up_axis = motion.up_axis;
    out.source_format = motion.source_format;
    out.warnings = motion.warnings;

    const Skeleton& source = motion.skeleton;
    std::vector<bool> baked(source.joints.size(), false);
    out.skeleton = source;
    for (int j = 0; j < source.joint_count(); ++j) {
        baked[j] = needs_baking(source.joints[j]);
        if (baked[j]) out.skeleton.joints[j] = baked_joint(source.joints[j]);
    }
    out.skeleton.assign_columns();

    const int frames = motion.frame_count();
    out.frames.resize(frames, out.skeleton.channel_count());
    for (int j = 0; j < source.joint_count(); ++j) {
        const Joint& from = source.joints[j];
        const Joint& to = out.skeleton.joints[j];
        if (!baked[j]) {
            for (size_t i = 0; i < from.channels.size(); ++i)
                out.frames.col(to.first_column + Eigen::Index(i)) =
                    motion.frames.col(from.first_column + Eigen::Index(i));
            continue;
        }
        // Position channels keep their values; they come first in the baked joint.
        int next = to.first_column;
        for (size_t i = 0; i < from.channels.size(); ++i)
            if (is_position(from.channels[i]))
                out.frames.col(next++) = motion.frames.col(from.first_column + Eigen::Index(i));
        const std::vector<double> zeros(to.channels.size(), 0.0);
        for (int t = 0; t < frames; ++t) {
            const Quat local = local_transform(from, frame_span(motion.frames, t)).rotation;
            const std::span<double> row(out.frames.row(t).data() + to.first_column, to.channels.size());
            const std::span<const double> previous =
                t > 0 ? frame_span(out.frames, t - 1)
                            .subspan(static_cast<std::size_t>(to.first_column), to.channels.size())
                      : std::span<const double>(zeros);
            set_rotation_channels(to, local, previous, row);
        }
    }
    return out;
}

}  // namespace motex
