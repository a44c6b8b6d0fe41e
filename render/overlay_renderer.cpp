#include "render/overlay_renderer.h"

#include <GL/gl.h>
#include <GL/glext.h>

#include <cstddef>

namespace motex::render {

namespace {

constexpr int kFloatsPerVertex = 7;  // x, y, z, r, g, b, a

// The unit direction across the ribbon at a point: perpendicular to the ribbon's tangent and
// to the line of sight, so the ribbon shows its full width to the camera.
glm::vec3 across_view(const glm::vec3& tangent, const glm::vec3& to_eye) {
    glm::vec3 side = glm::cross(tangent, to_eye);
    float length = glm::length(side);
    if (length < 1e-6f) {  // looking straight along the ribbon: any perpendicular will do
        side = glm::cross(tangent, glm::vec3(0.0f, 1.0f, 0.0f));
        length = glm::length(side);
        if (length < 1e-6f) return {1.0f, 0.0f, 0.0f};
    }
    return side / length;
}

void push_vertex(std::vector<float>& out, const glm::vec3& p, const glm::vec4& c) {
    out.insert(out.end(), {p.x, p.y, p.z, c.r, c.g, c.b, c.a});
}

}  // namespace

void ribbon_triangles(const OverlayScene& scene, const glm::vec3& eye, std::vector<float>& out) {
    const std::vector<RibbonPoint>& points = scene.ribbon_points;
    for (const RibbonStrip& strip : scene.ribbons) {
        if (strip.count < 2 || strip.first < 0 || size_t(strip.first) + size_t(strip.count) > points.size()) continue;
        const RibbonPoint* p = points.data() + strip.first;
        glm::vec3 previous_left(0.0f), previous_right(0.0f);
        for (int i = 0; i < strip.count; ++i) {
            const glm::vec3 before = p[i > 0 ? i - 1 : i].position, after = p[i + 1 < strip.count ? i + 1 : i].position;
            const glm::vec3 offset = across_view(after - before, eye - p[i].position) * p[i].half_width;
            const glm::vec3 left = p[i].position + offset, right = p[i].position - offset;
            if (i > 0) {
                const glm::vec4 &c0 = p[i - 1].color, &c1 = p[i].color;
                push_vertex(out, previous_left, c0);
                push_vertex(out, previous_right, c0);
                push_vertex(out, left, c1);
                push_vertex(out, previous_right, c0);
                push_vertex(out, right, c1);
                push_vertex(out, left, c1);
            }
            previous_left = left;
            previous_right = right;
        }
    }
}

Result<OverlayRenderer> OverlayRenderer::create() {
    Result<ShaderProgram> ribbon = ShaderProgram::build("ribbon.vert", "ribbon.frag");
    if (!ribbon) return ribbon.error();
    Result<ShaderProgram> ground = ShaderProgram::build("ground_mark.vert", "ground_mark.frag");
    if (!ground) return ground.error();
    OverlayRenderer renderer;
    renderer.m_ribbon = std::move(*ribbon);
    renderer.m_ground = std::move(*ground);

    renderer.m_ribbon_vertex_array = make_vertex_array();
    glBindVertexArray(renderer.m_ribbon_vertex_array.get());
    renderer.m_ribbon_buffer = make_buffer();
    glBindBuffer(GL_ARRAY_BUFFER, renderer.m_ribbon_buffer.get());
    const GLsizei stride = kFloatsPerVertex * sizeof(float);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, stride, nullptr);
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 4, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(3 * sizeof(float)));

    const float corners[] = {-1, -1, 1, -1, 1, 1, -1, -1, 1, 1, -1, 1};
    renderer.m_ground_vertex_array = make_vertex_array();
    glBindVertexArray(renderer.m_ground_vertex_array.get());
    renderer.m_quad_buffer = make_buffer();
    glBindBuffer(GL_ARRAY_BUFFER, renderer.m_quad_buffer.get());
    glBufferData(GL_ARRAY_BUFFER, sizeof corners, corners, GL_STATIC_DRAW);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 2 * sizeof(float), nullptr);
    // One GroundMark per instance: place (centre, axis), size (lengths, outline, shape), colour.
    renderer.m_mark_buffer = make_buffer();
    glBindBuffer(GL_ARRAY_BUFFER, renderer.m_mark_buffer.get());
    const size_t offsets[] = {offsetof(GroundMark, center), offsetof(GroundMark, half_length),
                              offsetof(GroundMark, color)};
    for (GLuint i = 0; i < 3; ++i) {
        glEnableVertexAttribArray(1 + i);
        glVertexAttribPointer(1 + i, 4, GL_FLOAT, GL_FALSE, sizeof(GroundMark), reinterpret_cast<void*>(offsets[i]));
        glVertexAttribDivisor(1 + i, 1);
    }
    glBindVertexArray(0);
    return renderer;
}

void OverlayRenderer::draw_ground_marks(const CameraMatrices& camera, const OverlayScene& scene) {
    if (scene.ground_marks.empty()) return;
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LEQUAL);
    glDepthMask(GL_FALSE);
    glEnable(GL_BLEND);
    glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);
    m_ground.use();
    m_ground.set("u_view_projection", camera.view_projection);
    glBindVertexArray(m_ground_vertex_array.get());
    upload_array_buffer(m_mark_buffer, m_mark_capacity, scene.ground_marks.data(),
                        scene.ground_marks.size() * sizeof(GroundMark));
    glDrawArraysInstanced(GL_TRIANGLES, 0, 6, GLsizei(scene.ground_marks.size()));
    glBindVertexArray(0);
    glDisable(GL_BLEND);
    glDepthMask(GL_TRUE);
    glDepthFunc(GL_LESS);
}

void OverlayRenderer::draw_ribbons(const CameraMatrices& camera, const OverlayScene& scene) {
    m_vertices.clear();
    ribbon_triangles(scene, camera.eye, m_vertices);
    if (m_vertices.empty()) return;
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LEQUAL);
    glDepthMask(GL_FALSE);  // trails cross themselves; none may hide another
    glEnable(GL_BLEND);
    glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);
    m_ribbon.use();
    m_ribbon.set("u_view_projection", camera.view_projection);
    glBindVertexArray(m_ribbon_vertex_array.get());
    upload_array_buffer(m_ribbon_buffer, m_ribbon_capacity, m_vertices.data(), m_vertices.size() * sizeof(float));
    glDrawArrays(GL_TRIANGLES, 0, GLsizei(m_vertices.size() / kFloatsPerVertex));
    glBindVertexArray(0);
    glDisable(GL_BLEND);
    glDepthMask(GL_TRUE);
    glDepthFunc(GL_LESS);
}

}  // namespace motex::render
