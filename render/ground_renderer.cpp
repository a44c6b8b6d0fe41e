#include "render/ground_renderer.h"

#include <GL/gl.h>
#include <GL/glext.h>

#include <algorithm>
#include <cmath>
#include <limits>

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
    renderer.m_empty_vertex_array = make_vertex_array();

    const float corners[] = {-1, -1, 1, -1, 1, 1, -1, -1, 1, 1, -1, 1};
    renderer.m_quad_vertex_array = make_vertex_array();
    glBindVertexArray(renderer.m_quad_vertex_array.get());
    renderer.m_quad_buffer = make_buffer();
    glBindBuffer(GL_ARRAY_BUFFER, renderer.m_quad_buffer.get());
    glBufferData(GL_ARRAY_BUFFER, sizeof corners, corners, GL_STATIC_DRAW);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 2 * sizeof(float), nullptr);

    // The shadow quads share the corners and take one blob per instance.
    renderer.m_shadow_vertex_array = make_vertex_array();
    glBindVertexArray(renderer.m_shadow_vertex_array.get());
    glBindBuffer(GL_ARRAY_BUFFER, renderer.m_quad_buffer.get());
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 2 * sizeof(float), nullptr);
    renderer.m_blob_buffer = make_buffer();
    glBindBuffer(GL_ARRAY_BUFFER, renderer.m_blob_buffer.get());
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 4, GL_FLOAT, GL_FALSE, sizeof(ShadowBlob), nullptr);
    glVertexAttribDivisor(1, 1);
    glBindVertexArray(0);

    // 16-bit float so a hundred faint blobs multiplied together do not band.
    renderer.m_shadow_texture = make_render_texture(GL_R16F, kShadowTextureSide, kShadowTextureSide, GL_RED, GL_FLOAT);
    GLint previous_framebuffer = 0;
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &previous_framebuffer);
    renderer.m_shadow_framebuffer = make_framebuffer();
    glBindFramebuffer(GL_FRAMEBUFFER, renderer.m_shadow_framebuffer.get());
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, renderer.m_shadow_texture.get(), 0);
    const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
    glBindFramebuffer(GL_FRAMEBUFFER, GLuint(previous_framebuffer));
    if (status != GL_FRAMEBUFFER_COMPLETE)
        return make_error("", "expected a float (R16F) render target for the ground shadows; the driver refused it");
    return renderer;
}

void GroundRenderer::draw_backdrop(const StageStyle& style) {
    glDisable(GL_DEPTH_TEST);
    glDepthMask(GL_FALSE);
    glDisable(GL_BLEND);
    m_backdrop.use();
    m_backdrop.set("u_top_color", style.backdrop_top);
    m_backdrop.set("u_bottom_color", style.backdrop_bottom);
    glBindVertexArray(m_empty_vertex_array.get());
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
    m_ground.set("u_shadow_rect", m_shadow_rect);
    m_ground.set("u_shadow_extent", m_shadow_extent);
    m_ground.set("u_shadow", 0);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, m_shadow_texture.get());
    glBindVertexArray(m_quad_vertex_array.get());
    glDrawArrays(GL_TRIANGLES, 0, 6);
    glBindVertexArray(0);
    glBindTexture(GL_TEXTURE_2D, 0);
    glDisable(GL_BLEND);
}

}  // namespace motex::render

namespace motex::render {

namespace {

// Where the blobs' squares (shaders/shadow.vert: kReach radii from the centre) fall on the
// ground: corner x, z and size x, z in metres, zero size when there is nothing to shade.
glm::vec4 shadow_bounds(std::span<const ShadowBlob> blobs) {
    constexpr float kReach = 2.2f;
    glm::vec2 low(std::numeric_limits<float>::max()), high(std::numeric_limits<float>::lowest());
    for (const ShadowBlob& b : blobs) {
        const float reach = kReach * b.z;
        low = glm::min(low, glm::vec2(b.x - reach, b.y - reach));
        high = glm::max(high, glm::vec2(b.x + reach, b.y + reach));
    }
    if (blobs.empty() || !(high.x > low.x) || !(high.y > low.y)) return glm::vec4(0.0f);
    return {low, high - low};
}

// The texels of the texture's corner that cover `rect` (x, z sizes in its .z, .w).
glm::ivec2 shadow_texels(const glm::vec4& rect) {
    const auto texels = [](float metres) {
        // Compared as floats first: a pose far out (or not finite) must not overflow the int.
        const float wanted = std::ceil(metres / GroundRenderer::kShadowTexelMetres);
        constexpr int kLeast = 16, kMost = GroundRenderer::kShadowTextureSide;
        return wanted >= float(kLeast) ? (wanted < float(kMost) ? int(wanted) : kMost) : kLeast;
    };
    return {texels(rect.z), texels(rect.w)};
}

// World (x, 0, z) inside `rect` onto the texture's clip square [-1, 1]^2.
glm::mat4 ground_to_texture(const glm::vec4& rect) {
    glm::mat4 m(0.0f);
    m[0][0] = 2.0f / rect.z;  // x -> clip x
    m[2][1] = 2.0f / rect.w;  // z -> clip y
    m[3] = glm::vec4(-1.0f - 2.0f * rect.x / rect.z, -1.0f - 2.0f * rect.y / rect.w, 0.0f, 1.0f);
    return m;
}

}  // namespace

void GroundRenderer::update_shadows(std::span<const ShadowBlob> blobs, const StageStyle& style) {
    m_shadow_rect = shadow_bounds(blobs);
    if (m_shadow_rect.z <= 0.0f) return;
    GLint previous_framebuffer = 0;
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &previous_framebuffer);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, m_shadow_framebuffer.get());
    glDisable(GL_SCISSOR_TEST);
    glDisable(GL_DEPTH_TEST);
    glDepthMask(GL_FALSE);
    // All of it: the linear filter reads half a texel past the drawn corner.
    glClearColor(1.0f, 1.0f, 1.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    const glm::ivec2 texels = shadow_texels(m_shadow_rect);
    m_shadow_extent = glm::vec2(texels) / float(kShadowTextureSide);
    glViewport(0, 0, texels.x, texels.y);
    // Each blob keeps (1 - its alpha) of what is there: the blend the blobs had on screen.
    glEnable(GL_BLEND);
    glBlendFunc(GL_ZERO, GL_ONE_MINUS_SRC_ALPHA);
    m_shadow.use();
    m_shadow.set("u_view_projection", ground_to_texture(m_shadow_rect));
    m_shadow.set("u_darkness", style.shadow_darkness);
    glBindVertexArray(m_shadow_vertex_array.get());
    upload_array_buffer(m_blob_buffer, m_blob_capacity, blobs.data(), blobs.size_bytes());
    glDrawArraysInstanced(GL_TRIANGLES, 0, 6, GLsizei(blobs.size()));
    glBindVertexArray(0);
    glDisable(GL_BLEND);
    glDepthMask(GL_TRUE);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, GLuint(previous_framebuffer));
}

}  // namespace motex::render
