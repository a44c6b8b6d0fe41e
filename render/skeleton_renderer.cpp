#include "render/skeleton_renderer.h"

#include <GL/gl.h>
#include <GL/glext.h>

#include <algorithm>
#include <cmath>

namespace motex::render {

namespace {

constexpr float kMinBoneLength = 1e-3f;  // metres

// A bone is at most ~10 pixels thick and a joint ~6 across at the default framing, so a few
// hundred triangles each only cost time under a CPU rasterizer without showing: 12 sides
// around keep both round on screen.
constexpr int kMeshSegments = 12;
constexpr int kBoneShoulderRings = 3;
constexpr int kJointRings = 8;

// Maps the unit bone (+Y from 0 to 1, radius 1) onto the segment from -> to with `radius`.
glm::mat4 bone_matrix(const glm::vec3& from, const glm::vec3& to, float radius) {
    const glm::vec3 axis = to - from;
    const float length = glm::length(axis);
    const glm::vec3 y = axis / length;
    const glm::vec3 helper = std::abs(y.y) < 0.9f ? glm::vec3(0.0f, 1.0f, 0.0f) : glm::vec3(1.0f, 0.0f, 0.0f);
    const glm::vec3 x = glm::normalize(glm::cross(helper, y));
    const glm::vec3 z = glm::cross(x, y);  // x, y, z right-handed
    return glm::mat4(glm::vec4(x * radius, 0.0f), glm::vec4(axis, 0.0f), glm::vec4(z * radius, 0.0f), glm::vec4(from, 1.0f));
}

glm::mat4 sphere_matrix(const glm::vec3& center, float radius) {
    return glm::mat4(glm::vec4(radius, 0, 0, 0), glm::vec4(0, radius, 0, 0), glm::vec4(0, 0, radius, 0), glm::vec4(center, 1.0f));
}

}  // namespace

Result<SkeletonRenderer> SkeletonRenderer::create() {
    Result<ShaderProgram> program = ShaderProgram::build("lit.vert", "lit.frag");
    if (!program) return program.error();
    SkeletonRenderer renderer;
    renderer.m_program = std::move(*program);
    renderer.m_bone_mesh = InstancedMesh(make_bone(kBoneShoulderRings, kMeshSegments));
    renderer.m_joint_mesh = InstancedMesh(make_sphere(kJointRings, kMeshSegments));
    return renderer;
}

void SkeletonRenderer::draw(const CameraMatrices& camera, const Lighting& lighting, const SkeletonPose& pose,
                            const SkeletonStyle& style) {
    add(pose, style);
    draw_added(camera, lighting);
}

void SkeletonRenderer::add(const SkeletonPose& pose, const SkeletonStyle& style) {
    for (int j = 0; j < pose.joint_count(); ++j) {
        const int parent = pose.parents[size_t(j)];
        const glm::vec3& p = pose.joints[size_t(j)];
        const bool end_site = pose.end_sites[size_t(j)] != 0;
        m_joints.push_back({sphere_matrix(p, style.joint_radius * (end_site ? 0.6f : 1.0f)), style.joint_color});
        if (parent < 0) continue;
        const glm::vec3& from = pose.joints[size_t(parent)];
        const float length = glm::length(p - from);
        if (length < kMinBoneLength) continue;
        const float radius = std::min(style.max_bone_radius, style.bone_radius_per_length * length);
        m_bones.push_back({bone_matrix(from, p, radius), style.bone_color});
    }
}

void SkeletonRenderer::draw_added(const CameraMatrices& camera, const Lighting& lighting) {
    if (m_bones.empty() && m_joints.empty()) return;
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_TRUE);
    glDisable(GL_BLEND);
    glEnable(GL_CULL_FACE);
    glCullFace(GL_BACK);
    glFrontFace(GL_CCW);
    m_program.use();
    m_program.set("u_view_projection", camera.view_projection);
    m_program.set("u_eye", camera.eye);
    m_program.set("u_key_direction", lighting.key_direction);
    m_program.set("u_fill_direction", lighting.fill_direction);
    m_bone_mesh.draw(m_bones);
    m_joint_mesh.draw(m_joints);
    glDisable(GL_CULL_FACE);
    m_bones.clear();
    m_joints.clear();
}

}  // namespace motex::render
