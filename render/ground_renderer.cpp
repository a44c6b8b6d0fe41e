#include "render/ground_renderer.h"

#include <GL/gl.h>
#include <GL/glext.h>

#include <algorithm>
#include <cmath>
#include <utility>

namespace motex::render {

Result<GroundRenderer> GroundRenderer::create() {
    Result<ShaderProgram> backdrop = ShaderProgram::build("backdrop.vert", "backdrop.frag");
    if (!backdrop) return backdrop.error();
    Result<ShaderProgram> ground = ShaderProgram::build("ground.vert", "ground.frag");
    if (!ground) return ground.error();
    Result<ShaderProgram> shadow = ShaderProgram::build("shadow.vert", "shadow.frag");
    if (!shadow) return shadow.error();

    GroundRenderer renderer;
    renderer.m_backdrop = std::move(*backdrop);
    renderer.m_ground = std::move(*ground);
    renderer.m_shadow = std::move(*shadow);
    glGenVertexArrays(1, &renderer.m_empty_vertex_array);

    const float corners[] = {-1, -1, 1, -1, 1, 1, -1, -1, 1, 1, -1, 1};
    glGenVertexArrays(1, &renderer.m_quad_vertex_array);
    glBindVertexArray(renderer.m_quad_vertex_array);
    glGenBuffers(1, &renderer.m_quad_buffer);
    glBindBuffer(GL_ARRAY_BUFFER, renderer.m_quad_buffer);
    glBufferData(GL_ARRAY_BUFFER, sizeof corners, corners, GL_STATIC_DRAW);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 2 * sizeof(float), nullptr);

    // The shadow quads share the corners and take one blob per instance.
    glGenVertexArrays(1, &renderer.m_shadow_vertex_array);
    glBindVertexArray(renderer.m_shadow_vertex_array);
    glBindBuffer(GL_ARRAY_BUFFER, renderer.m_quad_buffer);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 2 * sizeof(float), nullptr);
    glGenBuffers(1, &renderer.m_blob_buffer);
    glBindBuffer(GL_ARRAY_BUFFER, renderer.m_blob_buffer);
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 4, GL_FLOAT, GL_FALSE, sizeof(ShadowBlob), nullptr);
    glVertexAttribDivisor(1, 1);
    glBindVertexArray(0);
    return renderer;
}

GroundRenderer::~GroundRenderer() { release(); }

GroundRenderer::GroundRenderer(GroundRenderer&& other) noexcept { *this = std::move(other); }

GroundRenderer& GroundRenderer::operator=(GroundRenderer&& other) noexcept {
    if (this != &other) {
        release();
        m_backdrop = std::move(other.m_backdrop);
        m_ground = std::move(other.m_ground);
        m_shadow = std::move(other.m_shadow);
        m_empty_vertex_array = std::exchange(other.m_empty_vertex_array, 0);
        m_quad_vertex_array = std::exchange(other.m_quad_vertex_array, 0);
        m_quad_buffer = std::exchange(other.m_quad_buffer, 0);
        m_shadow_vertex_array = std::exchange(other.m_shadow_vertex_array, 0);
        m_blob_buffer = std::exchange(other.m_blob_buffer, 0);
    }
    return *this;
}

void GroundRenderer::release() {
    if (m_empty_vertex_array == 0) return;
    glDeleteVertexArrays(1, &m_empty_vertex_array);
    const GLuint vertex_arrays[] = {m_quad_vertex_array, m_shadow_vertex_array};
    glDeleteVertexArrays(2, vertex_arrays);
    const GLuint buffers[] = {m_quad_buffer, m_blob_buffer};
    glDeleteBuffers(2, buffers);
    m_empty_vertex_array = 0;
}

void GroundRenderer::draw_backdrop(const StageStyle& style) {
    glDisable(GL_DEPTH_TEST);
    glDepthMask(GL_FALSE);
    glDisable(GL_BLEND);
    m_backdrop.use();
    m_backdrop.set("u_top_color", style.backdrop_top);
    m_backdrop.set("u_bottom_color", style.backdrop_bottom);
    glBindVertexArray(m_empty_vertex_array);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glBindVertexArray(0);
    glDepthMask(GL_TRUE);
}

void GroundRenderer::draw_ground(const CameraMatrices& camera, const glm::vec3& center, const StageStyle& style) {
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_TRUE);
    glEnable(GL_BLEND);
    glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    m_ground.use();
    m_ground.set("u_view_projection", camera.view_projection);
    // Snap the square to whole metres so its edge never crawls; the grid is in world units anyway.
    const glm::vec2 snapped(std::round(center.x), std::round(center.z));
    m_ground.set("u_center", snapped);
    m_ground.set("u_half_size", style.ground_radius + 1.0f);
    m_ground.set("u_fade_center", glm::vec2(center.x, center.z));
    m_ground.set("u_fade_radius", style.ground_radius);
    m_ground.set("u_ground_color", style.ground);
    m_ground.set("u_minor_color", style.minor_line);
    m_ground.set("u_major_color", style.major_line);
    glBindVertexArray(m_quad_vertex_array);
    glDrawArrays(GL_TRIANGLES, 0, 6);
    glBindVertexArray(0);
    glDisable(GL_BLEND);
}

}  // namespace motex::render

namespace motex::render {

void GroundRenderer::draw_shadows(const CameraMatrices& camera, std::span<const ShadowBlob> blobs, const StageStyle& style) {
    if (blobs.empty()) return;
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LEQUAL);
    glDepthMask(GL_FALSE);  // blobs overlap each other; none may hide another
    glEnable(GL_BLEND);
    glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);
    m_shadow.use();
    m_shadow.set("u_view_projection", camera.view_projection);
    m_shadow.set("u_darkness", style.shadow_darkness);
    glBindVertexArray(m_shadow_vertex_array);
    glBindBuffer(GL_ARRAY_BUFFER, m_blob_buffer);
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(blobs.size_bytes()), blobs.data(), GL_STREAM_DRAW);
    glDrawArraysInstanced(GL_TRIANGLES, 0, 6, GLsizei(blobs.size()));
    glBindVertexArray(0);
    glDisable(GL_BLEND);
    glDepthMask(GL_TRUE);
    glDepthFunc(GL_LESS);
}

}  // namespace motex::render
