#pragma once
// Translucent overlays of the 3D view: thin camera-facing ribbons through world points (bone
// trails, stride flags) and flat shapes on the ground (footprints, stride lines). Colours are
// sRGB with straight alpha. What to draw is plain data (OverlayScene) the app fills; this
// class only turns it into GL draws.
#include <glm/glm.hpp>
#include <vector>

#include "core/error.h"
#include "render/gl_handle.h"
#include "render/orbit_camera.h"
#include "render/shader_program.h"

namespace motex::render {

// One point of a ribbon: world position (metres), half its width there (metres), colour.
struct RibbonPoint {
    glm::vec3 position{0.0f};
    float half_width = 0.005f;
    glm::vec4 color{1.0f};
};

// Points [first, first + count) of OverlayScene::ribbon_points, joined in order.
struct RibbonStrip {
    int first = 0;
    int count = 0;
};

enum class GroundShape : int { Ellipse = 0, Rectangle = 1 };

// A flat shape just above the ground (y = 0): centred at `center` (world x/z, metres),
// `half_length` metres along the unit horizontal `axis` and `half_width` across it.
// `outline` > 0 draws only a rim that many metres wide (a highlight), 0 fills it.
struct GroundMark {
    glm::vec2 center{0.0f};
    glm::vec2 axis{1.0f, 0.0f};
    float half_length = 0.1f;
    float half_width = 0.05f;
    float outline = 0.0f;
    float shape = float(GroundShape::Ellipse);
    glm::vec4 color{1.0f};
};

// Everything overlaid on one frame. The app refills it each frame; clear() keeps the storage.
struct OverlayScene {
    std::vector<RibbonPoint> ribbon_points;
    std::vector<RibbonStrip> ribbons;
    std::vector<GroundMark> ground_marks;

    void clear() {
        ribbon_points.clear();
        ribbons.clear();
        ground_marks.clear();
    }
    // Starts a new ribbon; the points added next belong to it.
    void begin_ribbon() { ribbons.push_back({int(ribbon_points.size()), 0}); }
    void add_point(const RibbonPoint& point) {
        ribbon_points.push_back(point);
        if (!ribbons.empty()) ++ribbons.back().count;
    }
    bool empty() const { return ribbon_points.empty() && ground_marks.empty(); }
};

class OverlayRenderer {
public:
    // Builds the shaders and buffers; needs a current GL context. Fails with the shader log.
    // Move-only (it owns its GL objects).
    static Result<OverlayRenderer> create();

    // The ground marks, blended over the ground and its shadows (depth tested, no depth
    // write). Call after GroundRenderer::draw_ground, before the characters.
    void draw_ground_marks(const CameraMatrices& camera, const OverlayScene& scene);
    // The ribbons, facing the camera, blended and depth tested against the characters (no
    // depth write). Call after the characters. Strips of fewer than two points are skipped.
    void draw_ribbons(const CameraMatrices& camera, const OverlayScene& scene);

private:
    OverlayRenderer() = default;

    ShaderProgram m_ribbon;
    ShaderProgram m_ground;
    GlVertexArray m_ribbon_vertex_array;
    GlBuffer m_ribbon_buffer;
    GlVertexArray m_ground_vertex_array;
    GlBuffer m_quad_buffer;
    GlBuffer m_mark_buffer;
    size_t m_ribbon_capacity = 0;   // bytes of m_ribbon_buffer
    size_t m_mark_capacity = 0;     // bytes of m_mark_buffer
    std::vector<float> m_vertices;  // ribbon triangles, reused every frame
};

// The triangles of the ribbons as the renderer draws them: for each strip of n >= 2 points,
// 6 (n - 1) vertices of 7 floats (x, y, z, r, g, b, a), each segment a quad widened across
// the view from `eye`. Appends to `out`. (Pure math, exposed for tests.)
void ribbon_triangles(const OverlayScene& scene, const glm::vec3& eye, std::vector<float>& out);

}  // namespace motex::render
