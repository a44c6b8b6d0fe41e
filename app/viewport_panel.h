#pragma once
// The 3D view: orbit camera (drag to orbit, wheel to zoom, F to frame), following the
// root of the shown pose, drawn by render::SceneRenderer, with the overlays of
// app/viewport_overlays.h (bone trails, footprints, stride marks) and their options. The view
// renders into its own multisampled render::SceneTarget, at a reduced scale (and at last
// without MSAA) while the picture moves and the frames run over budget, at full quality once
// it is still, and not at all when nothing it shows changed (the last picture is composited
// again).
#include <chrono>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "app/document.h"
#include "app/layout.h"
#include "app/viewport_overlays.h"
#include "render/orbit_camera.h"
#include "render/overlay_renderer.h"
#include "render/resolution_controller.h"
#include "render/scene_renderer.h"
#include "render/scene_target.h"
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

    // MSAA samples of the view's framebuffer (clamped to what the driver offers; 1 = none).
    void set_samples(int samples) { m_samples = samples; }
    // Renders at `scale` (0.25..1, clamped) always; nullopt: the dynamic scale (or full scale).
    void set_fixed_scale(std::optional<float> scale);
    // On (the window, --benchmark): a moving view renders at the scale the frame times allow.
    // Off (screenshots, scripts): always full scale unless a fixed scale is set.
    void set_dynamic_resolution(bool on) { m_dynamic = on; }
    // How the last picture of the view was rendered (full quality before the first).
    const render::RenderQuality& picture_quality() const { return m_picture_quality; }
    // How many times the view was rendered at each quality (not counting frames that reused it).
    const std::map<render::RenderQuality, int>& render_counts() const { return m_render_counts; }
    // The 3D view framebuffer's last failure ("" when it works; the view then draws straight
    // into the frame, without MSAA).
    const std::string& target_error() const { return m_target_error; }

private:
    // Everything the picture depends on: when it is the same as at the last render, the
    // resolved picture is composited again instead of drawn.
    struct SceneKey {
        glm::vec3 camera_target{0.0f};
        float yaw = 0.0f, pitch = 0.0f, distance = 0.0f, fov = 0.0f;
        int frame = -1;
        const Document* doc = nullptr;
        const Document* preview = nullptr;
        unsigned long long documents_generation = 0;
        bool trails = false, contacts = false, stride_marks = false;
        std::vector<int> trail_joints;
        std::vector<int> marks;
        int copies = 0;
        int width = 0, height = 0;
        bool operator==(const SceneKey&) const = default;
    };
    using Clock = std::chrono::steady_clock;

    void options_gui(const Layout& layout);
    void add_copies(const Document& doc, int frame);
    SceneKey scene_key(const Layout& layout, const Document* doc, const Document* preview, int frame,
                       std::span<const int> marks) const;
    void build_characters(const Document* doc, const Document* preview, int frame, std::span<const int> marks);
    // How to render now, or nullopt to reuse the last picture.
    std::optional<render::RenderQuality> choose_quality(bool changed, Clock::time_point now);
    void render_scene(render::SceneRenderer& renderer, const render::ViewRect& rect, render::RenderQuality quality,
                      bool with_overlays);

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

    render::SceneTarget m_target;
    render::ResolutionController m_resolution;
    int m_samples = 4;
    bool m_dynamic = false;
    std::optional<float> m_fixed_scale;
    std::string m_target_error;
    unsigned long long m_documents_generation = 0;  // counts set_documents calls
    SceneKey m_last_key;
    bool m_has_picture = false;  // the target holds the picture of m_last_key
    render::RenderQuality m_picture_quality;
    bool m_last_was_dynamic = false;  // the previous frame rendered at the controller's scale
    Clock::time_point m_last_display{};
    Clock::time_point m_last_change{};
    std::map<render::RenderQuality, int> m_render_counts;
};

}  // namespace motex::app
