#include "core/resample.h"

#include <algorithm>
#include <cmath>

namespace motex {

namespace {

struct RotationColumns {
    int column[3] = {-1, -1, -1};  // frame-image column of each axis of the joint's order
};

RotationColumns rotation_columns(const Joint& joint) {
    RotationColumns out;
    for (size_t i = 0; i < joint.channels.size(); ++i) {
        if (!is_rotation(joint.channels[i])) continue;
        for (int k = 0; k < 3; ++k)
            if (joint.rotation_order.axes[k] == channel_axis(joint.channels[i]))
                out.column[k] = joint.first_column + static_cast<int>(i);
    }
    return out;
}

Vec3 angles_at(const FrameImage& frames, int t, const RotationColumns& rc) {
    return {frames(t, rc.column[0]), frames(t, rc.column[1]), frames(t, rc.column[2])};
}

void interpolate_joint_rotation(const Motion& in, const Joint& joint, int i0, int i1, double a, int t_out,
                                FrameImage& out) {
    const RotationColumns rc = rotation_columns(joint);
    const Vec3 e0 = angles_at(in.frames, i0, rc), e1 = angles_at(in.frames, i1, rc);
    const Quat q = glm::slerp(euler_to_quat(joint.rotation_order, e0), euler_to_quat(joint.rotation_order, e1), a);
    const Vec3 hint = t_out > 0 ? angles_at(out, t_out - 1, rc) : e0 + a * (e1 - e0);
    const Vec3 e = quat_to_euler(joint.rotation_order, q, hint);
    for (int k = 0; k < 3; ++k) out(t_out, rc.column[k]) = e[k];
}

int rotation_channel_count(const Joint& joint) {
    return static_cast<int>(std::count_if(joint.channels.begin(), joint.channels.end(), is_rotation));
}

}  // namespace

Motion resample(const Motion& motion, double fps) {
    Motion out = motion;
    out.fps = fps;
    const int in_frames = motion.frame_count();
    if (in_frames == 0 || !(fps > 0.0)) return out;
    const int frames = static_cast<int>(std::floor(motion.duration() * fps + 1e-9)) + 1;
    out.frames.resize(frames, motion.channel_count());
    for (int t = 0; t < frames; ++t) {
        const double source = std::min(t * motion.fps / fps, double(in_frames - 1));
        const int i0 = static_cast<int>(std::floor(source));
        const int i1 = std::min(i0 + 1, in_frames - 1);
        const double a = source - i0;
        out.frames.row(t) = (1.0 - a) * motion.frames.row(i0) + a * motion.frames.row(i1);
        for (const Joint& joint : motion.skeleton.joints)
            if (rotation_channel_count(joint) == 3) interpolate_joint_rotation(motion, joint, i0, i1, a, t, out.frames);
    }
    return out;
}

}  // namespace motex
