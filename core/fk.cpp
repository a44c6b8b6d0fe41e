#include "core/fk.h"

namespace motex {

JointTransform local_transform(const Joint& joint, std::span<const double> frame) {
    JointTransform local;
    local.position = joint.offset;
    Vec3 angles(0.0);
    for (size_t i = 0; i < joint.channels.size(); ++i) {
        const ChannelType c = joint.channels[i];
        const double value = frame[joint.first_column + i];
        const Axis axis = channel_axis(c);
        if (is_position(c)) {
            local.position[static_cast<int>(axis)] = value;
            continue;
        }
        for (int k = 0; k < 3; ++k)
            if (joint.rotation_order.axes[k] == axis) angles[k] = value;
    }
    if (joint.has_rotation_channels()) {
        const Quat r = euler_to_quat(joint.rotation_order, angles);
        local.rotation = joint.axis * r * glm::conjugate(joint.axis);
    }
    return local;
}

void set_rotation_channels(const Joint& joint, const Quat& local_rotation, std::span<const double> hint,
                           std::span<double> out) {
    // Slot k of the rotation order for each rotation channel, -1 for position channels.
    auto slot_of = [&](ChannelType c) {
        if (!is_rotation(c)) return -1;
        for (int k = 0; k < 3; ++k)
            if (joint.rotation_order.axes[k] == channel_axis(c)) return k;
        return -1;
    };
    Vec3 previous(0.0);
    for (std::size_t i = 0; i < joint.channels.size(); ++i)
        if (const int k = slot_of(joint.channels[i]); k >= 0) previous[k] = hint[i];
    const bool no_axis = joint.axis == Quat(1.0, 0.0, 0.0, 0.0);  // BVH: the rotation as it is, to the bit
    const Quat r = no_axis ? local_rotation : glm::conjugate(joint.axis) * local_rotation * joint.axis;
    const Vec3 angles = quat_to_euler(joint.rotation_order, r, previous);
    for (std::size_t i = 0; i < joint.channels.size(); ++i)
        if (const int k = slot_of(joint.channels[i]); k >= 0) out[i] = angles[k];
}

void world_transforms(const Skeleton& skeleton, std::span<const double> frame, std::span<JointTransform> out) {
    for (int j = 0; j < skeleton.joint_count(); ++j) {
        const Joint& joint = skeleton.joints[j];
        const JointTransform local = local_transform(joint, frame);
        if (joint.parent < 0) {
            out[j] = local;
            continue;
        }
        const JointTransform& parent = out[joint.parent];
        out[j].position = parent.position + parent.rotation * local.position;
        out[j].rotation = parent.rotation * local.rotation;
    }
}

std::vector<Vec3> rest_positions(const Skeleton& skeleton) {
    std::vector<Vec3> out(skeleton.joints.size());
    for (int j = 0; j < skeleton.joint_count(); ++j) {
        const Joint& joint = skeleton.joints[j];
        out[j] = joint.parent < 0 ? joint.offset : out[joint.parent] + joint.offset;
    }
    return out;
}

PoseTrack forward_kinematics(const Motion& motion) {
    PoseTrack track(motion.frame_count(), motion.skeleton.joint_count());
    for (int t = 0; t < motion.frame_count(); ++t)
        world_transforms(motion.skeleton, frame_span(motion.frames, t), track.frame(t));
    return track;
}

}  // namespace motex
