#include "app/layout.h"

#include <algorithm>
#include <cmath>

namespace motex::app {

float stride_ruler_height(float font_size) { return 20.0f * font_size / 13.0f; }

float timeline_strip_height(const StripMetrics& m) {
    const float frame_row = m.font_size + 2.0f * m.frame_padding_y;  // ImGui::GetFrameHeight()
    const float separator = 1.0f;
    const float rows = frame_row + stride_ruler_height(m.font_size) + frame_row + separator + m.font_size;
    return rows + 4.0f * m.item_spacing_y + 2.0f * m.window_padding_y;
}

Layout compute_layout(float display_width, float display_height, float framebuffer_scale, float timeline_height) {
    Layout layout;
    layout.width = display_width;
    layout.height = display_height;
    layout.timeline_height = std::clamp(timeline_height, 0.0f, display_height * 0.5f);
    const float strip_pixels = layout.timeline_height * framebuffer_scale;
    layout.viewport.x = 0;
    layout.viewport.y = int(std::lround(strip_pixels));
    layout.viewport.width = int(std::lround(display_width * framebuffer_scale));
    layout.viewport.height = std::max(0, int(std::lround(display_height * framebuffer_scale - strip_pixels)));
    return layout;
}

Layout without_right_strip(const Layout& layout, float logical_width) {
    Layout left = layout;
    const float strip = std::clamp(logical_width, 0.0f, layout.width);
    const float framebuffer_scale = layout.width > 0.0f ? float(layout.viewport.width) / layout.width : 1.0f;
    left.width = layout.width - strip;
    left.viewport.width = std::max(0, layout.viewport.width - int(std::lround(strip * framebuffer_scale)));
    return left;
}

}  // namespace motex::app
