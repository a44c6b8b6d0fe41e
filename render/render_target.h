#pragma once
// Where a frame is drawn: the window's own framebuffer, or an offscreen framebuffer
// (multisampled and resolved, or single-sampled and drawn straight into its texture) that is
// read back as RGBA8 (screenshots, tests, benchmarks).
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "core/error.h"
#include "render/gl_handle.h"

namespace motex::render {

// Binds the window's framebuffer, sets the viewport to all of it and clears its colour.
void begin_window_frame(int framebuffer_width, int framebuffer_height, const glm::vec3& clear_color);

// Blocks until every GL command issued so far has finished (for timing frames).
void wait_for_gpu();

class OffscreenTarget {
public:
    // width x height pixels (at least 1, at most GL_MAX_RENDERBUFFER_SIZE), `samples` MSAA
    // samples (clamped to GL_MAX_SAMPLES; 1 = none). Fails when the driver refuses the size.
    // Move-only (it owns its GL objects).
    static Result<OffscreenTarget> create(int width, int height, int samples);

    int width() const { return m_width; }
    int height() const { return m_height; }

    // Binds the framebuffer drawn into (the multisampled one, if any), viewport = all of it,
    // and clears its colour.
    void begin_frame(const glm::vec3& clear_color);
    // Resolves the samples and returns width x height RGBA8 pixels, top row first, alpha 255.
    std::vector<std::uint8_t> read_rgba8();
    // The resolved colour as a texture (valid after read_rgba8 or resolve), e.g. for ImGui::Image.
    unsigned int color_texture() const { return m_resolved_texture.get(); }
    // Resolves the samples into the texture (nothing to do when single-sampled).
    void resolve();

private:
    OffscreenTarget() = default;
    unsigned int drawn_framebuffer() const {
        return m_multisampled_framebuffer ? m_multisampled_framebuffer.get() : m_resolved_framebuffer.get();
    }

    int m_width = 0;
    int m_height = 0;
    GlFramebuffer m_multisampled_framebuffer;  // empty when single-sampled
    GlRenderbuffer m_color_renderbuffer;
    GlRenderbuffer m_depth_renderbuffer;
    GlFramebuffer m_resolved_framebuffer;
    GlTexture m_resolved_texture;
};

}  // namespace motex::render
