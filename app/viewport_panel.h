#pragma once
// The 3D view: orbit camera (drag to orbit, wheel to zoom, F to frame), following the
// root of the shown pose, drawn by render::SceneRenderer, with the overlays of
// app/viewport_overlays.h (bone trails, footprints, stride marks) and their options.
#include <span>
#include <vector>

#include "app/document.h"
#include "app/layout.h"
#include "app/viewport_overlays.h"
#include "render/orbit_camera.h"
#include "render/overlay_renderer.h"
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
    // The shown clip or the preview was rebuilt (either may be null): recomputes the overlays
    // that depend on them. Both must stay alive until the next call or display().
    void set_documents(const Document* doc, const Document* preview);
    // Draws frame `frame` of `doc` (or just the stage when there is none) into layout.viewport,
    // and of `preview` (a synthesized walk, may be null) a metre to the side, in green, with the
    // overlays turned on; `marks` are the clip's stride marks. Each holds its last frame once
    // `frame` is past its end. `doc` and `preview` must be the ones of set_documents.
    void display(render::SceneRenderer& renderer, const Layout& layout, const Document* doc, const Document* preview,
                 int frame, std::span<const int> marks);
    // The small help overlay in the top-right corner, and the overlay options (bottom right).
    void gui(const Layout& layout);

    // Which overlays show (the View menu and `set-view` in scripts change them).
    OverlayOptions& overlay_options() { return m_options; }
    const ViewportOverlays& overlays() const { return m_overlays; }
    // Draws the clip `copies` times (1 to kMaxCopies; clamped) in a grid beside it, each at its own
    // frame offset: a load for frame-time measurements (`motex --skeletons K`).
    void set_copies(int copies);
    static constexpr int kMaxCopies = 64;

private:
    void options_gui(const Layout& layout);
    void add_copies(const Document& doc, int frame);

    render::OrbitCamera m_camera;
    render::SkeletonPose m_pose;
    render::SkeletonStyle m_style;
    render::SkeletonPose m_preview_pose;
    // Green: nothing else on screen is (ImGui's own accents are blue).
    render::SkeletonStyle m_preview_style{{0.16f, 0.72f, 0.38f}, {0.86f, 0.94f, 0.88f}};
    OverlayOptions m_options;
    ViewportOverlays m_overlays;
    render::OverlayScene m_scene;  // refilled every frame
    int m_copies = 1;
    std::vector<render::SkeletonPose> m_copy_poses;
    std::vector<render::SceneCharacter> m_characters;  // reused every frame
};

}  // namespace motex::app
