#pragma once
// Where a frame is drawn: the window's own framebuffer, or an offscreen framebuffer
// (multisampled and resolved, or single-sampled and drawn straight into its texture) that is
// read back as RGBA8 (screenshots, tests, benchmarks).
#include <cstdint>
#include <glm/glm.hpp>
#include <string>
#include <utility>
#include <vector>

#include "core/error.h"
#include "render/gl_handle.h"

namespace motex::render {

// Binds the window's framebuffer, sets the viewport to all of it and clears its colour.
void begin_window_frame(int framebuffer_width, int framebuffer_height, const glm::vec3& clear_color);

// Blocks until every GL command issued so far has finished (for timing frames).
void wait_for_gpu();

// The GL objects of a colour + depth target: multisampled renderbuffers resolved into a
// texture, or with one sample the texture drawn into directly (a multisampled renderbuffer
// asked for 1 sample may get more: Mesa's llvmpipe rounds it up to 4). Move-only.
struct FramebufferSet {
    int width = 0;
    int height = 0;
    int samples = 0;
    GlFramebuffer multisampled;  // empty with one sample
    GlRenderbuffer color;        // the multisampled colour; empty with one sample
    GlRenderbuffer depth;
    GlFramebuffer resolved;  // the texture's
    GlTexture texture;       // RGBA8

    bool empty() const { return !resolved; }
    // The framebuffer a frame is drawn into.
    unsigned int drawn() const { return multisampled ? multisampled.get() : resolved.get(); }
    // Resolves the samples into the texture (nothing with one sample). Leaves the read and draw
    // framebuffers bound to the set's; the caller binds what it needs next.
    void resolve_samples() const;
};

// width x height pixels (at least 1, at most GL_MAX_RENDERBUFFER_SIZE) with `samples` (1 to
// GL_MAX_SAMPLES). The draw framebuffer bound before is bound again. Fails, naming `what`,
// when the driver refuses the framebuffer or reports a GL error.
Result<FramebufferSet> make_framebuffer_set(int width, int height, int samples, const std::string& what);

class OffscreenTarget {
public:
    // width x height pixels (at least 1, at most GL_MAX_RENDERBUFFER_SIZE), `samples` MSAA
    // samples (clamped to GL_MAX_SAMPLES; 1 = none). Fails when the driver refuses the size.
    // Move-only (it owns its GL objects).
    static Result<OffscreenTarget> create(int width, int height, int samples);

    int width() const { return m_set.width; }
    int height() const { return m_set.height; }

    // Binds the framebuffer drawn into (the multisampled one, if any), viewport = all of it,
    // and clears its colour.
    void begin_frame(const glm::vec3& clear_color);
    // Resolves the samples and returns width x height RGBA8 pixels, top row first, alpha 255.
    std::vector<std::uint8_t> read_rgba8();
    // The resolved colour as a texture (valid after read_rgba8 or resolve), e.g. for ImGui::Image.
    unsigned int color_texture() const { return m_set.texture.get(); }
    // Resolves the samples into the texture (nothing to do when single-sampled).
    void resolve();

private:
    explicit OffscreenTarget(FramebufferSet set) : m_set(std::move(set)) {}

    FramebufferSet m_set;
};

}  // namespace motex::render
