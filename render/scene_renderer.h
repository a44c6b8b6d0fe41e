#pragma once
// One 3D view of the scene: backdrop, ground grid, shadows and every character, into a
// rectangle of the bound framebuffer. What the app's viewport panel calls each frame.
#include <span>
#include <string>
#include <vector>

#include "core/error.h"
#include "render/ground_renderer.h"
#include "render/orbit_camera.h"
#include "render/overlay_renderer.h"
#include "render/skeleton_renderer.h"
#include "render/world_frame.h"

namespace motex::render {

// Framebuffer pixels, origin at the bottom left (GL's convention).
struct ViewRect {
    int x = 0;
    int y = 0;
    int width = 0;
    int height = 0;
};

struct SceneCharacter {
    const SkeletonPose* pose = nullptr;  // borrowed for the draw call
    SkeletonStyle style;
};

class SceneRenderer {
public:
    // Needs a current GL context; fails with the shader log.
    static Result<SceneRenderer> create();

    // Draws the scene into `rect`, leaving the viewport set to it: the stage, the ground marks
    // of `overlays` (may be null), the characters, then the overlays' ribbons. Checks GL errors
    // after drawing; gl_errors() returns the latest report (empty when clean). The bones and
    // joints of all characters take two instanced draw calls per level of detail in use.
    void draw(const ViewRect& rect, const OrbitCamera& camera, std::span<const SceneCharacter> characters,
              const OverlayScene* overlays = nullptr);

    const std::string& gl_errors() const { return m_gl_errors; }
    // Triangles of the skeletons in the last draw (render/mesh_detail.h sets how many).
    long skeleton_triangles() const { return m_skeleton.last_triangle_count(); }
    StageStyle& stage_style() { return m_stage; }

private:
    SceneRenderer(GroundRenderer ground, SkeletonRenderer skeleton, OverlayRenderer overlay)
        : m_ground(std::move(ground)), m_skeleton(std::move(skeleton)), m_overlay(std::move(overlay)) {}

    GroundRenderer m_ground;
    SkeletonRenderer m_skeleton;
    OverlayRenderer m_overlay;
    StageStyle m_stage;
    std::vector<ShadowBlob> m_blobs;  // reused every frame
    std::string m_gl_errors;
};

// Soft shadow blobs for a pose: a broad one under the root and one per joint, tighter and
// darker the nearer the joint is to the ground. Appends to `out`.
void add_shadow_blobs(const SkeletonPose& pose, std::vector<ShadowBlob>& out);

// Lights fixed to the camera (key from its upper left, fill from the right) so the figure is
// lit from the front whichever way the user orbits.
Lighting camera_lighting(const CameraMatrices& camera);

}  // namespace motex::render
