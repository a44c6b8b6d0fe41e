#pragma once
// The viewport's overlays for the shown motions: bone trails of chosen joints, footprints
// where each foot was planted, and the document's stride marks on the ground. Everything
// that depends only on a document (contacts, every frame's trail positions, the marks'
// places) is computed when the document, the marks or the chosen joints change; each frame
// only picks what shows around the current frame into a render::OverlayScene.
#include <glm/glm.hpp>
#include <span>
#include <string>
#include <vector>

#include "app/document.h"
#include "app/model/viewport_overlays.h"
#include "render/overlay_renderer.h"

namespace motex::app {

// Overlay colours, sRGB: none is the bones' orange or the preview's green, and the stride
// marks take the timeline ruler's colours (app/stride_ruler.cpp).
namespace overlay_colors {
inline constexpr glm::vec3 kTrail{0.93f, 0.38f, 0.86f};        // magenta
inline constexpr glm::vec3 kLeftFoot{0.52f, 0.45f, 1.0f};      // violet blue
inline constexpr glm::vec3 kRightFoot{1.0f, 0.32f, 0.36f};     // red
inline constexpr glm::vec3 kStrideLine{0.47f, 0.84f, 0.98f};   // the ruler's mark
inline constexpr glm::vec3 kBandEven{0.204f, 0.329f, 0.486f};  // the ruler's bands
inline constexpr glm::vec3 kBandOdd{0.157f, 0.251f, 0.384f};
}  // namespace overlay_colors

// The overlays of one shown motion (the clip or the synthesized preview), in the render world.
class MotionOverlay {
public:
    // Recomputes everything for `doc` drawn shifted by `offset` (metres), trails following
    // `trail_joints` (indices into doc's skeleton; others are ignored). The document must
    // outlive the next build() or clear().
    void build(const Document& doc, const glm::vec3& offset, std::span<const int> trail_joints);
    void clear();
    bool empty() const { return m_frames == 0; }
    // Trails of the chosen joints around `frame`: the last second and the next half second.
    void add_trails(int frame, render::OverlayScene& out) const;
    // Every footprint, the ones planted at `frame` highlighted.
    void add_footprints(int frame, render::OverlayScene& out) const;

private:
    struct Print {
        FootSide side;
        int first, last;
        glm::vec2 center;  // world x/z
        glm::vec2 axis;    // heel to toe, unit
    };
    int m_frames = 0;
    double m_fps = 30.0;
    std::vector<Print> m_prints;
    std::vector<std::vector<glm::vec3>> m_tracks;  // per trail joint, per frame, world
};

class ViewportOverlays {
public:
    // The shown clip changed (null: none): recomputes its overlays. Keeps the chosen trail joints when the new clip has
    // joints of those names, else chooses the defaults (root and toes).
    void set_clip(const Document* doc);
    // The preview changed (null: none), drawn shifted by `offset` metres.
    void set_preview(const Document* preview, const glm::vec3& offset);
    // The clip's stride marks (frames, ascending); cheap when they did not change.
    void set_marks(std::span<const int> marks);
    // Fills `out` (cleared first) with the overlays of frame `frame` that `options` turn on.
    void build_frame(int frame, const OverlayOptions& options, render::OverlayScene& out) const;

    // The clip's joint names and whether each has a trail (for the options' joint list).
    const std::vector<std::string>& joint_names() const { return m_joint_names; }
    bool has_trail(int joint) const;
    void set_trail(int joint, bool on);
    const Document* clip() const { return m_clip; }
    // The joints that have a trail, ascending.
    std::vector<int> trail_joints() const;

private:
    void rebuild_clip();
    void rebuild_preview();
    void add_stride_marks(int frame, render::OverlayScene& out) const;

    const Document* m_clip = nullptr;
    const Document* m_preview = nullptr;
    glm::vec3 m_preview_offset{0.0f};
    MotionOverlay m_clip_overlay;
    MotionOverlay m_preview_overlay;
    std::vector<std::string> m_joint_names;
    std::vector<char> m_trail;  // per clip joint
    std::vector<int> m_marks;
    struct MarkPlace {
        int index;         // into m_marks
        glm::vec2 center;  // world x/z
        glm::vec2 across;  // unit, across the walking direction (to the walker's left)
        glm::vec2 forward;
    };
    std::vector<MarkPlace> m_mark_places;
};

}  // namespace motex::app
