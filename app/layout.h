#pragma once
// Where the panels sit in the window. The 3D view fills everything above the timeline
// strip at the bottom; later panels (plots, synthesis) will take their share here.
#include "render/scene_renderer.h"

namespace motex::app {

struct Layout {
    float width = 0.0f;            // window, in ImGui (logical) units
    float height = 0.0f;
    float timeline_height = 0.0f;  // the bottom strip, logical units
    render::ViewRect viewport;     // the 3D view, framebuffer pixels (origin bottom left)
};

// `display` = logical window size, `framebuffer_scale` = framebuffer pixels per logical unit,
// `ui_scale` = the user's content scale (fonts and paddings grow with it).
Layout compute_layout(float display_width, float display_height, float framebuffer_scale, float ui_scale);

// `layout` with `logical_width` (clamped to the window) taken off its right edge: the 3D view
// and the overlays placed by layout.width stay left of a docked side window.
Layout without_right_strip(const Layout& layout, float logical_width);

}  // namespace motex::app
