#include "render/world_frame.h"

#include <algorithm>

namespace motex::render {

glm::vec3 WorldFrame::to_world(const Vec3& p) const {
    const Vec3 scaled = p * metres_per_unit;
    return z_up ? glm::vec3(float(scaled.x), float(scaled.z), float(-scaled.y))
                : glm::vec3(float(scaled.x), float(scaled.y), float(scaled.z));
}

WorldFrame world_frame_of(const Motion& motion) {
    return WorldFrame{motion.unit.metres_per_unit > 0.0 ? motion.unit.metres_per_unit : 1.0,
                      motion.up_axis == UpAxis::Z};
}

void pose_from_transforms(const Skeleton& skeleton, std::span<const JointTransform> transforms, const WorldFrame& frame,
                          SkeletonPose& out) {
    const size_t n = size_t(skeleton.joint_count());
    out.joints.resize(n);
    out.parents.resize(n);
    out.end_sites.resize(n);
    for (size_t j = 0; j < n && j < transforms.size(); ++j) {
        out.joints[j] = frame.to_world(transforms[j].position);
        out.parents[j] = skeleton.joints[j].parent;
        out.end_sites[j] = skeleton.joints[j].is_end_site ? 1 : 0;
    }
}

Bounds bounds_of(const SkeletonPose& pose) {
    if (pose.joints.empty()) return {};
    Bounds b{pose.joints[0], pose.joints[0]};
    for (const glm::vec3& p : pose.joints) {
        b.min = glm::min(b.min, p);
        b.max = glm::max(b.max, p);
    }
    return b;
}

}  // namespace motex::render
