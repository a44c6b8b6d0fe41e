#include "render/skeleton_renderer.h"

#include <GL/gl.h>
#include <GL/glext.h>

#include <algorithm>
#include <cmath>

namespace motex::render {

namespace {

constexpr float kMinBoneLength = 1e-3f;  // metres

// Maps the unit bone (+Y from 0 to 1, radius 1) onto the segment from -> to with `radius`.
glm::mat4 bone_matrix(const glm::vec3& from, const glm::vec3& to, float radius) {
    const glm::vec3 axis = to - from;
    const float length = glm::length(axis);
    const glm::vec3 y = axis / length;
    const glm::vec3 helper = std::abs(y.y) < 0.9f ? glm::vec3(0.0f, 1.0f, 0.0f) : glm::vec3(1.0f, 0.0f, 0.0f);
    const glm::vec3 x = glm::normalize(glm::cross(helper, y));
    const glm::vec3 z = glm::cross(x, y);  // x, y, z right-handed
    return glm::mat4(glm::vec4(x * radius, 0.0f), glm::vec4(axis, 0.0f), glm::vec4(z * radius, 0.0f),
                     glm::vec4(from, 1.0f));
}

glm::mat4 sphere_matrix(const glm::vec3& center, float radius) {
    return glm::mat4(glm::vec4(radius, 0, 0, 0), glm::vec4(0, radius, 0, 0), glm::vec4(0, 0, radius, 0),
                     glm::vec4(center, 1.0f));
}

glm::vec3 srgb_to_linear(const glm::vec3& c) { return glm::pow(c, glm::vec3(2.2f)); }

}  // namespace

Result<SkeletonRenderer> SkeletonRenderer::create() {
    Result<ShaderProgram> program = ShaderProgram::build("lit.vert", "lit.frag");
    if (!program) return program.error();
    SkeletonRenderer renderer;
    renderer.m_program = std::move(*program);
    for (size_t level = 0; level < kMeshDetails.size(); ++level) {
        const MeshDetail& detail = kMeshDetails[level];
        renderer.m_bone_meshes[level] = InstancedMesh(make_bone(detail.shoulder_rings, detail.segments));
        renderer.m_joint_meshes[level] = InstancedMesh(make_sphere(detail.sphere_rings, detail.segments));
    }
    return renderer;
}

void SkeletonRenderer::add(const SkeletonPose& pose, const SkeletonStyle& style) {
    // The shader takes linear colours: converted once per instance here, not per vertex there.
    const glm::vec3 joint_color = srgb_to_linear(style.joint_color);
    const glm::vec3 bone_color = srgb_to_linear(style.bone_color);
    for (int j = 0; j < pose.joint_count(); ++j) {
        const int parent = pose.parents[size_t(j)];
        const glm::vec3& p = pose.joints[size_t(j)];
        const bool end_site = pose.end_sites[size_t(j)] != 0;
        const float joint_radius = style.joint_radius * (end_site ? 0.6f : 1.0f);
        m_joints.push_back({{sphere_matrix(p, joint_radius), joint_color}, p, p, joint_radius});
        if (parent < 0) continue;
        const glm::vec3& from = pose.joints[size_t(parent)];
        const float length = glm::length(p - from);
        if (length < kMinBoneLength) continue;
        const float radius = std::min(style.max_bone_radius, style.bone_radius_per_length * length);
        m_bones.push_back({{bone_matrix(from, p, radius), bone_color}, from, p, radius});
    }
}

void SkeletonRenderer::sort_by_detail(const std::vector<QueuedSolid>& queued, const CameraMatrices& camera,
                                      int viewport_height_px, Levels& out) {
    for (std::vector<MeshInstance>& level : out) level.clear();
    const float y_scale = camera.projection[1][1];
    const float height = float(viewport_height_px);
    for (const QueuedSolid& solid : queued) {
        // The end nearer the eye is the larger on screen.
        const float radius_px =
            std::max(projected_radius_px(camera.view_projection, y_scale, solid.from, solid.radius, height),
                     projected_radius_px(camera.view_projection, y_scale, solid.to, solid.radius, height));
        out[size_t(detail_level(radius_px))].push_back(solid.instance);
    }
}

long SkeletonRenderer::draw_levels(std::array<InstancedMesh, kMeshDetails.size()>& meshes, Levels& levels) {
    long triangles = 0;
    for (size_t level = 0; level < meshes.size(); ++level) {
        meshes[level].draw(levels[level]);
        triangles += long(meshes[level].triangle_count()) * long(levels[level].size());
    }
    return triangles;
}

void SkeletonRenderer::draw_added(const CameraMatrices& camera, const Lighting& lighting, int viewport_height_px) {
    m_last_triangle_count = 0;
    if (m_bones.empty() && m_joints.empty()) return;
    sort_by_detail(m_bones, camera, viewport_height_px, m_bone_levels);
    sort_by_detail(m_joints, camera, viewport_height_px, m_joint_levels);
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
    m_last_triangle_count = draw_levels(m_bone_meshes, m_bone_levels) + draw_levels(m_joint_meshes, m_joint_levels);
    glDisable(GL_CULL_FACE);
    m_bones.clear();
    m_joints.clear();
}

}  // namespace motex::render
