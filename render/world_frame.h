#pragma once
// The render world: metres, Y up, right-handed. A motion's own unit and up axis are
// converted here once, so everything downstream (grid, camera, shadow) is in metres.
#include <glm/glm.hpp>
#include <span>
#include <vector>

#include "core/fk.h"
#include "core/motion.h"

namespace motex::render {

// Maps a motion's coordinates to the render world: scale by metres_per_unit, then, for a
// Z-up motion, rotate -90 degrees about X so its +Z becomes +Y (x, y, z) -> (x, z, -y).
struct WorldFrame {
    double metres_per_unit = 1.0;
    bool z_up = false;

    glm::vec3 to_world(const Vec3& p) const;
};

WorldFrame world_frame_of(const Motion& motion);

// One pose of one skeleton in the render world, what the renderer draws.
struct SkeletonPose {
    std::vector<glm::vec3> joints;  // world position of every joint, metres
    std::vector<int> parents;       // parent index per joint, -1 for roots
    std::vector<char> end_sites;    // non-zero where the joint is an end site (a leaf tip)

    int joint_count() const { return static_cast<int>(joints.size()); }
};

// Fills `out` from FK transforms (core/fk.h) of `skeleton`; `transforms` must hold
// skeleton.joint_count() entries. Reuses out's storage, so per-frame calls do not allocate.
void pose_from_transforms(const Skeleton& skeleton, std::span<const JointTransform> transforms, const WorldFrame& frame,
                          SkeletonPose& out);

// Axis-aligned bounds of a set of poses in the render world.
struct Bounds {
    glm::vec3 min{0.0f};
    glm::vec3 max{0.0f};
    glm::vec3 center() const { return 0.5f * (min + max); }
    glm::vec3 size() const { return max - min; }
};
Bounds bounds_of(const SkeletonPose& pose);

}  // namespace motex::render
