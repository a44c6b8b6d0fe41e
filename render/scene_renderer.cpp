#include "render/scene_renderer.h"

#include <GL/gl.h>
#include <GL/glext.h>

#include <algorithm>
#include <cmath>

#include "render/gl_check.h"

namespace motex::render {

Result<SceneRenderer> SceneRenderer::create() {
    Result<GroundRenderer> ground = GroundRenderer::create();
    if (!ground) return ground.error();
    Result<SkeletonRenderer> skeleton = SkeletonRenderer::create();
    if (!skeleton) return skeleton.error();
    Result<OverlayRenderer> overlay = OverlayRenderer::create();
    if (!overlay) return overlay.error();
    SceneRenderer renderer(std::move(*ground), std::move(*skeleton), std::move(*overlay));
    renderer.m_gl_errors = take_gl_errors("creating the scene renderer");
    return renderer;
}

void add_shadow_blobs(const SkeletonPose& pose, std::vector<ShadowBlob>& out) {
    if (pose.joints.empty()) return;
    const glm::vec3& root = pose.joints[0];
    out.emplace_back(root.x, root.z, 0.42f, 0.55f);
    for (int j = 1; j < pose.joint_count(); ++j) {
        const glm::vec3& p = pose.joints[size_t(j)];
        const float height = std::max(p.y, 0.0f);
        const float radius = 0.06f + 0.22f * height;
        const float strength = 0.32f * std::exp(-height / 0.35f);
        if (strength > 0.01f) out.emplace_back(p.x, p.z, radius, strength);  // fainter ones do not show
    }
}

Lighting camera_lighting(const CameraMatrices& camera) {
    // Columns of the inverse view rotation are the camera's right, up and back axes in the world.
    const glm::mat3 camera_to_world = glm::transpose(glm::mat3(camera.view));
    Lighting lighting;
    lighting.key_direction = glm::normalize(camera_to_world * glm::vec3(-0.55f, 0.75f, 0.45f));
    lighting.fill_direction = glm::normalize(camera_to_world * glm::vec3(0.8f, 0.1f, 0.35f));
    return lighting;
}

void SceneRenderer::draw(const ViewRect& rect, const OrbitCamera& camera, std::span<const SceneCharacter> characters,
                         const OverlayScene* overlays) {
    if (rect.width <= 0 || rect.height <= 0) return;
    m_blobs.clear();
    for (const SceneCharacter& c : characters)
        if (c.pose != nullptr) add_shadow_blobs(*c.pose, m_blobs);
    m_ground.update_shadows(m_blobs, m_stage);

    glViewport(rect.x, rect.y, rect.width, rect.height);
    glEnable(GL_SCISSOR_TEST);
    glScissor(rect.x, rect.y, rect.width, rect.height);
    glClear(GL_DEPTH_BUFFER_BIT);

    const CameraMatrices matrices = camera.matrices(float(rect.width) / float(rect.height));
    m_ground.draw_backdrop(m_stage);
    m_ground.draw_ground(matrices, camera.target, m_stage);
    if (overlays != nullptr) m_overlay.draw_ground_marks(matrices, *overlays);

    const Lighting lighting = camera_lighting(matrices);
    for (const SceneCharacter& c : characters)
        if (c.pose != nullptr) m_skeleton.add(*c.pose, c.style);
    m_skeleton.draw_added(matrices, lighting, rect.height);
    if (overlays != nullptr) m_overlay.draw_ribbons(matrices, *overlays);

    glDisable(GL_SCISSOR_TEST);
    glUseProgram(0);
    m_gl_errors = take_gl_errors("drawing the scene");
}

}  // namespace motex::render
