#pragma once
// The 3D view: orbit camera (drag to orbit, wheel to zoom, F to frame), following the
// root of the shown pose, drawn by render::SceneRenderer.
#include "app/document.h"
#include "app/layout.h"
#include "render/orbit_camera.h"
#include "render/scene_renderer.h"
#include "render/world_frame.h"

struct ImGuiIO;

namespace motex::app {

class ViewportPanel {
public:
    // Frames the figure of `doc` from its side: call when a document is opened.
    void reset_camera(const Document& doc);
    // Mouse and keys that ImGui's windows did not take.
    void handle_input(const ImGuiIO& io, const Document* doc, int frame);
    // Keeps the camera target on the root (horizontally; at the clip's mean root height so the
    // walk's bob does not shake the view).
    void follow(const Document& doc, int frame);
    // Draws frame `frame` of `doc` (or just the stage when there is none) into layout.viewport,
    // and of `preview` (a synthesized walk, may be null) a metre to the side, in green. Each
    // holds its last frame once `frame` is past its end.
    void display(render::SceneRenderer& renderer, const Layout& layout, const Document* doc, const Document* preview,
                 int frame);
    // The small help overlay in the top-right corner.
    void gui(const Layout& layout);

private:
    render::OrbitCamera m_camera;
    render::SkeletonPose m_pose;
    render::SkeletonStyle m_style;
    render::SkeletonPose m_preview_pose;
    // Green: nothing else on screen is (ImGui's own accents are blue).
    render::SkeletonStyle m_preview_style{{0.16f, 0.72f, 0.38f}, {0.86f, 0.94f, 0.88f}};
};

}  // namespace motex::app
