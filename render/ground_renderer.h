#pragma once
// The stage under the character: a vertical-gradient backdrop, and the y = 0 ground with
// a grid in metres (1 m lines, 10 cm subdivisions), world axes, and soft shadow blobs.
#include <span>

#include <glm/glm.hpp>

#include "core/error.h"
#include "render/orbit_camera.h"
#include "render/shader_program.h"

namespace motex::render {

struct StageStyle {
    glm::vec3 backdrop_top{0.235f, 0.243f, 0.259f};
    glm::vec3 backdrop_bottom{0.122f, 0.125f, 0.133f};
    glm::vec3 ground{0.160f, 0.164f, 0.172f};
    glm::vec3 minor_line{0.235f, 0.243f, 0.255f};
    glm::vec3 major_line{0.345f, 0.357f, 0.376f};
    float ground_radius = 12.0f;  // metres from the camera target where the ground has faded out
    float shadow_darkness = 0.7f;  // how dark a full shadow is, 0..1
};

// A soft round shadow on the ground: centre x/z (metres), radius (metres), strength
// (1 darkens the centre to about 63% of the full shadow).
using ShadowBlob = glm::vec4;

class GroundRenderer {
public:
    // Needs a current GL context; fails with the shader log.
    static Result<GroundRenderer> create();
    ~GroundRenderer();
    GroundRenderer(GroundRenderer&& other) noexcept;
    GroundRenderer& operator=(GroundRenderer&& other) noexcept;
    GroundRenderer(const GroundRenderer&) = delete;
    GroundRenderer& operator=(const GroundRenderer&) = delete;

    // Fills the viewport with the backdrop; no depth write.
    void draw_backdrop(const StageStyle& style);
    // Draws the ground around `center` (x/z of the camera target), blended over the backdrop,
    // writing depth.
    void draw_ground(const CameraMatrices& camera, const glm::vec3& center, const StageStyle& style);
    // Darkens the ground under each blob (one small instanced quad per blob, so the cost
    // follows the shadow's area, not the screen's). Call after draw_ground.
    void draw_shadows(const CameraMatrices& camera, std::span<const ShadowBlob> blobs, const StageStyle& style);

private:
    GroundRenderer() = default;
    void release();

    ShaderProgram m_backdrop;
    ShaderProgram m_ground;
    ShaderProgram m_shadow;
    unsigned int m_empty_vertex_array = 0;  // core profile needs a VAO even for gl_VertexID draws
    unsigned int m_quad_vertex_array = 0;
    unsigned int m_quad_buffer = 0;
    unsigned int m_shadow_vertex_array = 0;
    unsigned int m_blob_buffer = 0;
};

}  // namespace motex::render
