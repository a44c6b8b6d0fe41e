#include "core/root_motion.h"

#include <cmath>

#include "core/fk.h"

namespace motex {

namespace {

Vec3 up_vector(UpAxis up) { return up == UpAxis::Y ? Vec3(0.0, 1.0, 0.0) : Vec3(0.0, 0.0, 1.0); }

// The heading frame's forward axis: BVH characters face +Z in a Y-up world; in a Z-up
// world we take +Y. Sideways is up x forward (the character's left).
Vec3 forward_vector(UpAxis up) { return up == UpAxis::Y ? Vec3(0.0, 0.0, 1.0) : Vec3(0.0, 1.0, 0.0); }

Quat yaw_rotation(double heading_deg, UpAxis up) { return glm::angleAxis(radians(heading_deg), up_vector(up)); }

// The parent's world transform of the motion joint: constant over time by construction.
JointTransform static_parent_world(const Motion& motion, int joint) {
    const int parent = motion.skeleton.joints[joint].parent;
    if (parent < 0 || motion.frame_count() == 0) return {};
    std::vector<JointTransform> world(motion.skeleton.joints.size());
    world_transforms(motion.skeleton, frame_span(motion.frames, 0), world);
    return world[parent];
}

JointTransform compose(const JointTransform& parent, const JointTransform& local) {
    return {parent.position + parent.rotation * local.position, parent.rotation * local.rotation};
}

JointTransform relative_to(const JointTransform& parent, const JointTransform& world) {
    const Quat inverse = glm::conjugate(parent.rotation);
    return {inverse * (world.position - parent.position), inverse * world.rotation};
}

bool channels_constant(const Motion& motion, const Joint& joint) {
    for (size_t i = 0; i < joint.channels.size(); ++i) {
        const auto column = motion.frames.col(joint.first_column + static_cast<Eigen::Index>(i));
        if (column.size() > 0 && column.maxCoeff() - column.minCoeff() > 1e-9) return false;
    }
    return true;
}

bool position_channels_move(const Motion& motion, const Joint& joint) {
    if (!joint.has_position_channels()) return false;
    return !channels_constant(motion, joint);
}

}  // namespace

double heading_of(const Quat& rotation, UpAxis up) {
    const Vec3 u = up_vector(up);
    const double along = glm::dot(Vec3(rotation.x, rotation.y, rotation.z), u);
    return degrees(2.0 * std::atan2(along, rotation.w));
}

int root_motion_joint(const Motion& motion) {
    const Skeleton& skeleton = motion.skeleton;
    if (skeleton.joint_count() == 0 || !channels_constant(motion, skeleton.joints[0])) return 0;
    // The first child of every joint in one pass (the lowest index wins): Skeleton::children
    // scans the whole skeleton, and the walk below may go 100000 joints deep.
    std::vector<int> first_child(skeleton.joints.size(), -1);
    for (int j = skeleton.joint_count() - 1; j > 0; --j)
        if (skeleton.joints[j].parent >= 0) first_child[skeleton.joints[j].parent] = j;
    // Walk down the first-child chain while each joint stands still.
    int joint = 0;
    for (;;) {
        const int child = first_child[joint];
        if (child < 0) return 0;
        if (position_channels_move(motion, skeleton.joints[child])) return child;
        if (!channels_constant(motion, skeleton.joints[child])) return 0;
        joint = child;
    }
}

RootDeltas encode_root_motion(const Motion& motion) {
    const int frames = motion.frame_count();
    const UpAxis up = motion.up_axis;
    const Vec3 u = up_vector(up), f = forward_vector(up), s = glm::cross(u, f);
    const int joint = root_motion_joint(motion);
    const Joint& root_joint = motion.skeleton.joints[joint];
    const RotationOrder& order = root_joint.rotation_order;
    const JointTransform parent = static_parent_world(motion, joint);

    RootDeltas out;
    out.joint = joint;
    out.fps = motion.fps;
    out.values.setZero(frames, kRootDeltaColumns);
    if (frames == 0) return out;

    Vec3 previous_position(0.0);
    double previous_heading = 0.0;
    Vec3 previous_tilt(0.0);
    for (int t = 0; t < frames; ++t) {
        const JointTransform root = compose(parent, local_transform(root_joint, frame_span(motion.frames, t)));
        double heading = heading_of(root.rotation, up);
        if (t > 0) heading = unwrap_degrees(heading, previous_heading);
        const Quat tilt_rotation = glm::conjugate(yaw_rotation(heading, up)) * root.rotation;
        const Vec3 tilt = quat_to_euler(order, tilt_rotation, previous_tilt);

        auto row = out.values.row(t);
        row[kHeight] = glm::dot(root.position, u);
        row[kTiltX] = tilt.x;
        row[kTiltY] = tilt.y;
        row[kTiltZ] = tilt.z;
        if (t == 0) {
            out.start_position = root.position;
            out.start_heading = heading;
        } else {
            const Vec3 step = glm::conjugate(yaw_rotation(previous_heading, up)) * (root.position - previous_position);
            row[kForwardSpeed] = glm::dot(step, f) * motion.fps;
            row[kSidewaysSpeed] = glm::dot(step, s) * motion.fps;
            row[kYawRate] = (heading - previous_heading) * motion.fps;
        }
        previous_position = root.position;
        previous_heading = heading;
        previous_tilt = tilt;
    }
    if (frames > 1) {
        out.values(0, kForwardSpeed) = out.values(1, kForwardSpeed);
        out.values(0, kSidewaysSpeed) = out.values(1, kSidewaysSpeed);
        out.values(0, kYawRate) = out.values(1, kYawRate);
    }
    return out;
}

namespace {

// Writes one frame's local transform of the motion joint into its channels.
void write_root_channels(Motion& motion, int joint, int frame, const JointTransform& local_transform_value,
                         Vec3& angle_hint) {
    const Joint& root = motion.skeleton.joints[joint];
    const Vec3& position = local_transform_value.position;
    const Quat local = glm::conjugate(root.axis) * local_transform_value.rotation * root.axis;
    const Vec3 angles = quat_to_euler(root.rotation_order, local, angle_hint);
    angle_hint = angles;
    for (size_t i = 0; i < root.channels.size(); ++i) {
        const ChannelType c = root.channels[i];
        const int axis = static_cast<int>(channel_axis(c));
        double& value = motion.frames(frame, root.first_column + static_cast<int>(i));
        if (is_position(c)) {
            value = position[axis];
            continue;
        }
        for (int k = 0; k < 3; ++k)
            if (static_cast<int>(root.rotation_order.axes[k]) == axis) value = angles[k];
    }
}

// The root's current Euler values, used as the continuity hint for the first frame.
Vec3 current_root_angles(const Motion& motion, int joint, int frame) {
    const Joint& root = motion.skeleton.joints[joint];
    Vec3 angles(0.0);
    for (size_t i = 0; i < root.channels.size(); ++i) {
        if (!is_rotation(root.channels[i])) continue;
        for (int k = 0; k < 3; ++k)
            if (root.rotation_order.axes[k] == channel_axis(root.channels[i]))
                angles[k] = motion.frames(frame, root.first_column + static_cast<int>(i));
    }
    return angles;
}

}  // namespace

void decode_root_motion(const RootDeltas& deltas, Motion& motion) {
    const int frames = motion.frame_count();
    if (frames == 0 || deltas.values.rows() != frames) return;
    const UpAxis up = motion.up_axis;
    const Vec3 u = up_vector(up), f = forward_vector(up), s = glm::cross(u, f);
    const int joint = deltas.joint;
    const RotationOrder& order = motion.skeleton.joints[joint].rotation_order;
    const JointTransform parent = static_parent_world(motion, joint);

    Vec3 position = deltas.start_position;
    double heading = deltas.start_heading;
    Vec3 angle_hint = current_root_angles(motion, joint, 0);
    for (int t = 0; t < frames; ++t) {
        const auto row = deltas.values.row(t);
        if (t > 0) {
            const Vec3 local_step = (row[kForwardSpeed] * f + row[kSidewaysSpeed] * s) / motion.fps;
            position += yaw_rotation(heading, up) * local_step;
            heading += row[kYawRate] / motion.fps;
        }
        position += (row[kHeight] - glm::dot(position, u)) * u;
        const Quat rotation =
            yaw_rotation(heading, up) * euler_to_quat(order, Vec3(row[kTiltX], row[kTiltY], row[kTiltZ]));
        write_root_channels(motion, joint, t, relative_to(parent, {position, rotation}), angle_hint);
    }
}

}  // namespace motex
