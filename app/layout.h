#pragma once
// Where the panels sit in the window. The 3D view fills everything above the timeline
// strip at the bottom; later panels (plots, synthesis) will take their share here.
#include "render/scene_renderer.h"

namespace motex::app {

struct Layout {
    float width = 0.0f;  // window, in ImGui (logical) units
    float height = 0.0f;
    float timeline_height = 0.0f;  // the bottom strip, logical units
    render::ViewRect viewport;     // the 3D view, framebuffer pixels (origin bottom left)
};

// The sizes the bottom strip's rows are made of (logical units): ImGui's font size and style.
struct StripMetrics {
    float font_size = 13.0f;
    float frame_padding_y = 3.0f;
    float item_spacing_y = 4.0f;
    float window_padding_y = 8.0f;
};

// The stride ruler's height: 20 units at ImGui's default 13-unit font, growing with the font.
float stride_ruler_height(float font_size);

// The bottom strip's height: the frame slider, the stride ruler, the edit buttons, a separator
// and the status line, each whole, with the spacing between them and the window's padding.
float timeline_strip_height(const StripMetrics& metrics);

// `display` = logical window size, `framebuffer_scale` = framebuffer pixels per logical unit,
// `timeline_height` = the bottom strip's (at most half the window).
Layout compute_layout(float display_width, float display_height, float framebuffer_scale, float timeline_height);

// `layout` with `logical_width` (clamped to the window) taken off its right edge: the 3D view
// and the overlays placed by layout.width stay left of a docked side window.
Layout without_right_strip(const Layout& layout, float logical_width);

}  // namespace motex::app
