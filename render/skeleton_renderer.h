#pragma once
// Draws a pose of a skeleton (render/world_frame.h) as lit, tapered bones from each joint
// to its children and a sphere at every joint. The narrow interface of STYLE.md rule 12.
#include <vector>

#include <glm/glm.hpp>

#include "core/error.h"
#include "render/instanced_mesh.h"
#include "render/orbit_camera.h"
#include "render/shader_program.h"
#include "render/world_frame.h"

namespace motex::render {

struct SkeletonStyle {
    glm::vec3 bone_color{0.95f, 0.52f, 0.16f};   // sRGB; a warm orange nothing else on screen uses
    glm::vec3 joint_color{0.93f, 0.90f, 0.84f};  // sRGB
    float max_bone_radius = 0.042f;               // metres, at a bone's thickest point
    float bone_radius_per_length = 0.14f;         // thinner for short bones (fingers, toes)
    float joint_radius = 0.026f;                  // metres; end sites get 60% of it
};

// Where the key and fill lights come from, in the render world (towards the light, unit).
struct Lighting {
    glm::vec3 key_direction{0.0f, 1.0f, 0.0f};
    glm::vec3 fill_direction{0.0f, 1.0f, 0.0f};
};

class SkeletonRenderer {
public:
    // Builds the shaders and meshes; needs a current GL context. Fails with the shader log.
    static Result<SkeletonRenderer> create();

    // Draws into the bound framebuffer with depth testing. Bones shorter than 1 mm (BVH joints
    // that sit on their parent) are skipped.
    void draw(const CameraMatrices& camera, const Lighting& lighting, const SkeletonPose& pose, const SkeletonStyle& style);

    // Batches: add() queues a pose, draw_added() draws every queued pose in two instanced draw
    // calls in all (bones, joints), however many skeletons, and empties the queue.
    void add(const SkeletonPose& pose, const SkeletonStyle& style);
    void draw_added(const CameraMatrices& camera, const Lighting& lighting);
    // Triangles of one bone and of one joint sphere (what a skeleton costs to draw).
    int bone_triangles() const { return m_bone_mesh.triangle_count(); }
    int joint_triangles() const { return m_joint_mesh.triangle_count(); }

private:
    SkeletonRenderer() = default;

    ShaderProgram m_program;
    InstancedMesh m_bone_mesh;
    InstancedMesh m_joint_mesh;
    std::vector<MeshInstance> m_bones;   // queued by add(), storage reused every frame
    std::vector<MeshInstance> m_joints;  // queued by add(), storage reused every frame
};

}  // namespace motex::render
