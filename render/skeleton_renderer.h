#pragma once
// Draws poses of skeletons (render/world_frame.h) as lit, tapered bones from each joint to
// its children and a sphere at every joint. The narrow interface of STYLE.md rule 12.
#include <array>
#include <glm/glm.hpp>
#include <vector>

#include "core/error.h"
#include "render/instanced_mesh.h"
#include "render/mesh_detail.h"
#include "render/orbit_camera.h"
#include "render/shader_program.h"
#include "render/world_frame.h"

namespace motex::render {

struct SkeletonStyle {
    glm::vec3 bone_color{0.95f, 0.52f, 0.16f};   // sRGB; a warm orange nothing else on screen uses
    glm::vec3 joint_color{0.93f, 0.90f, 0.84f};  // sRGB
    float max_bone_radius = 0.042f;              // metres, at a bone's thickest point
    float bone_radius_per_length = 0.14f;        // thinner for short bones (fingers, toes)
    float joint_radius = 0.026f;                 // metres; end sites get 60% of it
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

    // add() queues a pose; draw_added() draws every queued pose into the bound framebuffer
    // with depth testing, and empties the queue. Each bone and joint gets the detail its size
    // on screen needs (render/mesh_detail.h), so there are two instanced draw calls per level
    // in use, however many skeletons. Bones shorter than 1 mm (BVH joints that sit on their
    // parent) are skipped.
    void add(const SkeletonPose& pose, const SkeletonStyle& style);
    void draw_added(const CameraMatrices& camera, const Lighting& lighting, int viewport_height_px);

    // Triangles the last draw_added() drew: what the skeletons on screen cost the vertex stage.
    long last_triangle_count() const { return m_last_triangle_count; }

private:
    SkeletonRenderer() = default;

    // A queued bone or joint: its instance and the points its size on screen is taken at.
    struct QueuedSolid {
        MeshInstance instance;
        glm::vec3 from;
        glm::vec3 to;  // the same point for a sphere
        float radius;  // metres
    };
    using Levels = std::array<std::vector<MeshInstance>, kMeshDetails.size()>;
    static void sort_by_detail(const std::vector<QueuedSolid>& queued, const CameraMatrices& camera,
                               int viewport_height_px, Levels& out);
    long draw_levels(std::array<InstancedMesh, kMeshDetails.size()>& meshes, Levels& levels);

    ShaderProgram m_program;
    std::array<InstancedMesh, kMeshDetails.size()> m_bone_meshes;
    std::array<InstancedMesh, kMeshDetails.size()> m_joint_meshes;
    // Storage reused every frame.
    std::vector<QueuedSolid> m_bones;
    std::vector<QueuedSolid> m_joints;
    Levels m_bone_levels;
    Levels m_joint_levels;
    long m_last_triangle_count = 0;
};

}  // namespace motex::render
