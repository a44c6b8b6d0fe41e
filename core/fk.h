#pragma once
// Forward kinematics: world joint positions and rotations from a frame of the image.
#include <span>
#include <vector>

#include "core/motion.h"

namespace motex {

struct JointTransform {
    Vec3 position{0.0};
    Quat rotation{1.0, 0.0, 0.0, 0.0};
};

// The joint's transform relative to its parent for one frame (a row of the frame image):
// translation = offset with each position channel replacing its component (BVH position
// channels are the local translation, as Blender reads them), rotation = axis * R * axis^-1.
JointTransform local_transform(const Joint& joint, std::span<const double> frame);

// The inverse of local_transform's rotation: the joint's rotation channel values (degrees)
// for the local rotation `local_rotation` (axis * R * axis^-1). hint and out are indexed like
// joint.channels (same size); of all Euler solutions the one nearest the hint's rotation
// values (usually the previous frame's) is written to out's rotation channels, so a sequence
// of frames stays continuous. Position channels of out are left alone; a rotation axis the
// joint has no channel for reads as 0 and is not written.
void set_rotation_channels(const Joint& joint, const Quat& local_rotation, std::span<const double> hint,
                           std::span<double> out);

// World transforms of every joint for one frame. `out` must hold joint_count() entries.
void world_transforms(const Skeleton& skeleton, std::span<const double> frame, std::span<JointTransform> out);

// World positions of the rest pose (offsets only, channels ignored).
std::vector<Vec3> rest_positions(const Skeleton& skeleton);

// World transforms of every joint at every frame, frame-major: at(t, j).
class PoseTrack {
public:
    PoseTrack() = default;
    PoseTrack(int frames, int joints) : m_frames(frames), m_joints(joints), m_data(size_t(frames) * joints) {}

    int frame_count() const { return m_frames; }
    int joint_count() const { return m_joints; }
    const JointTransform& at(int frame, int joint) const { return m_data[size_t(frame) * m_joints + joint]; }
    std::span<JointTransform> frame(int t) { return {m_data.data() + size_t(t) * m_joints, size_t(m_joints)}; }
    std::span<const JointTransform> frame(int t) const {
        return {m_data.data() + size_t(t) * m_joints, size_t(m_joints)};
    }

private:
    int m_frames = 0;
    int m_joints = 0;
    std::vector<JointTransform> m_data;
};

PoseTrack forward_kinematics(const Motion& motion);

inline std::span<const double> frame_span(const FrameImage& frames, int t) {
    return {frames.data() + Eigen::Index(t) * frames.cols(), size_t(frames.cols())};
}

}  // namespace motex
