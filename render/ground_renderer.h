#pragma once
// The stage under the character: a vertical-gradient backdrop, and the y = 0 ground with
// a grid in metres (1 m lines, 10 cm subdivisions), world axes, and soft shadow blobs. The
// blobs are drawn into a small ground-aligned texture first, which the ground then samples:
// under a CPU rasterizer a few hundred overlapping blended quads per frame at full screen
// resolution and 4x MSAA were the most expensive pass of the view.
#include <glm/glm.hpp>
#include <span>

#include "core/error.h"
#include "render/gl_handle.h"
#include "render/orbit_camera.h"
#include "render/shader_program.h"

namespace motex::render {

struct StageStyle {
    glm::vec3 backdrop_top{0.235f, 0.243f, 0.259f};
    glm::vec3 backdrop_bottom{0.122f, 0.125f, 0.133f};
    glm::vec3 ground{0.160f, 0.164f, 0.172f};
    glm::vec3 minor_line{0.235f, 0.243f, 0.255f};
    glm::vec3 major_line{0.345f, 0.357f, 0.376f};
    float ground_radius = 12.0f;   // metres from the camera target where the ground has faded out
    float shadow_darkness = 0.7f;  // how dark a full shadow is, 0..1
};

// A soft round shadow on the ground: centre x/z (metres), radius (metres), strength
// (1 darkens the centre to about 63% of the full shadow).
using ShadowBlob = glm::vec4;

class GroundRenderer {
public:
    // Needs a current GL context; fails with the shader log.
    // Move-only (it owns its GL objects).
    static Result<GroundRenderer> create();

    // Fills the viewport with the backdrop; no depth write.
    void draw_backdrop(const StageStyle& style);
    // Renders the blobs into the shadow texture (a texel per kShadowTexelMetres over their
    // bounds, at most kShadowTextureSide a side: a corner of the texture when the blobs cover
    // little ground, so one skeleton's shadows shade a tenth of the texels; overlapping blobs multiply, so the shadow
    // deepens where joints gather without going black). Call before the view's own drawing: it sets its own viewport,
    // turns the scissor test off, and binds the draw framebuffer that was bound back.
    void update_shadows(std::span<const ShadowBlob> blobs, const StageStyle& style);
    // Draws the ground around `center` (x/z of the camera target), darkened by the shadows of
    // the last update_shadows, blended over the backdrop, writing depth.
    void draw_ground(const CameraMatrices& camera, const glm::vec3& center, const StageStyle& style);

    static constexpr int kShadowTextureSide = 256;
    // The smallest blob (a foot on the ground) is 6 cm across its radius: three texels.
    static constexpr float kShadowTexelMetres = 0.02f;

private:
    GroundRenderer() = default;

    ShaderProgram m_backdrop;
    ShaderProgram m_ground;
    ShaderProgram m_shadow;
    GlVertexArray m_empty_vertex_array;  // core profile needs a VAO even for gl_VertexID draws
    GlVertexArray m_quad_vertex_array;
    GlBuffer m_quad_buffer;
    GlVertexArray m_shadow_vertex_array;
    GlBuffer m_blob_buffer;
    size_t m_blob_capacity = 0;  // bytes of the blob buffer
    GlTexture m_shadow_texture;  // R16F, 1 = unshadowed
    GlFramebuffer m_shadow_framebuffer;
    glm::vec4 m_shadow_rect{0.0f, 0.0f, 0.0f, 0.0f};  // world x, z of its corner; size x, z (0: no shadow)
    glm::vec2 m_shadow_extent{1.0f, 1.0f};            // of the texture that m_shadow_rect covers, in x and z
};

}  // namespace motex::render
