#include "render/render_target.h"

#include <GL/gl.h>
#include <GL/glext.h>

#include <algorithm>
#include <cstring>
#include <string>

#include "render/gl_check.h"

namespace motex::render {

namespace {

// A frame's depth is never read: the 3D view clears its own (render/scene_renderer.h) and the
// rest is ImGui. Under a CPU rasterizer clearing it was a memset of the whole window a frame.
void clear_colour_only(const glm::vec3& clear_color) {
    glClearColor(clear_color.r, clear_color.g, clear_color.b, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
}

}  // namespace

void begin_window_frame(int framebuffer_width, int framebuffer_height, const glm::vec3& clear_color) {
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glViewport(0, 0, std::max(framebuffer_width, 1), std::max(framebuffer_height, 1));
    clear_colour_only(clear_color);
}

void wait_for_gpu() { glFinish(); }

namespace {

// Multisampled colour and depth renderbuffers in their own framebuffer; the status of it.
GLenum attach_multisampled(FramebufferSet& set) {
    set.multisampled = make_framebuffer();
    glBindFramebuffer(GL_FRAMEBUFFER, set.multisampled.get());
    set.color = make_renderbuffer();
    glBindRenderbuffer(GL_RENDERBUFFER, set.color.get());
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, set.samples, GL_RGBA8, set.width, set.height);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, set.color.get());
    glBindRenderbuffer(GL_RENDERBUFFER, set.depth.get());
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, set.samples, GL_DEPTH24_STENCIL8, set.width, set.height);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, set.depth.get());
    return glCheckFramebufferStatus(GL_FRAMEBUFFER);
}

// The texture in its framebuffer, with the depth too when it is drawn into directly.
GLenum attach_resolved(FramebufferSet& set) {
    set.texture = make_render_texture(GL_RGBA8, set.width, set.height, GL_RGBA, GL_UNSIGNED_BYTE);
    set.resolved = make_framebuffer();
    glBindFramebuffer(GL_FRAMEBUFFER, set.resolved.get());
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, set.texture.get(), 0);
    if (set.samples == 1) {
        glBindRenderbuffer(GL_RENDERBUFFER, set.depth.get());
        glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH24_STENCIL8, set.width, set.height);
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, set.depth.get());
    }
    return glCheckFramebufferStatus(GL_FRAMEBUFFER);
}

}  // namespace

Result<FramebufferSet> make_framebuffer_set(int width, int height, int samples, const std::string& what) {
    GLint outer_framebuffer = 0;
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &outer_framebuffer);
    FramebufferSet set;
    set.width = width;
    set.height = height;
    set.samples = samples;
    set.depth = make_renderbuffer();
    const GLenum multisampled_status = samples > 1 ? attach_multisampled(set) : GLenum(GL_FRAMEBUFFER_COMPLETE);
    const GLenum resolved_status = attach_resolved(set);
    glBindRenderbuffer(GL_RENDERBUFFER, 0);
    glBindFramebuffer(GL_FRAMEBUFFER, GLuint(outer_framebuffer));

    const std::string errors = take_gl_errors(("creating " + what).c_str());
    if (multisampled_status != GL_FRAMEBUFFER_COMPLETE || resolved_status != GL_FRAMEBUFFER_COMPLETE || !errors.empty())
        return make_error("", "expected a complete framebuffer of " + std::to_string(width) + "x" +
                                  std::to_string(height) + " pixels for " + what + "; the driver refused it" +
                                  (errors.empty() ? "" : ": " + errors));
    return set;
}

void FramebufferSet::resolve_samples() const {
    if (!multisampled) return;
    glBindFramebuffer(GL_READ_FRAMEBUFFER, multisampled.get());
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, resolved.get());
    glBlitFramebuffer(0, 0, width, height, 0, 0, width, height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
}

Result<OffscreenTarget> OffscreenTarget::create(int width, int height, int samples) {
    GLint max_size = 0, max_samples = 0;
    glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &max_size);
    glGetIntegerv(GL_MAX_SAMPLES, &max_samples);
    if (width < 1 || height < 1 || width > max_size || height > max_size)
        return make_error("", "expected an image size between 1 and " + std::to_string(max_size) + " pixels, got " +
                                  std::to_string(width) + "x" + std::to_string(height));
    Result<FramebufferSet> set =
        make_framebuffer_set(width, height, std::clamp(samples, 1, std::max(max_samples, 1)), "the offscreen image");
    if (!set) return set.error();
    return OffscreenTarget(std::move(set).value());
}

void OffscreenTarget::begin_frame(const glm::vec3& clear_color) {
    glBindFramebuffer(GL_FRAMEBUFFER, m_set.drawn());
    glViewport(0, 0, m_set.width, m_set.height);
    clear_colour_only(clear_color);
}

void OffscreenTarget::resolve() {
    if (!m_set.multisampled) return;
    m_set.resolve_samples();
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

std::vector<std::uint8_t> OffscreenTarget::read_rgba8() {
    resolve();
    const int width = m_set.width, height = m_set.height;
    const size_t row_bytes = size_t(width) * 4;
    std::vector<std::uint8_t> bottom_up(row_bytes * size_t(height));
    glBindFramebuffer(GL_READ_FRAMEBUFFER, m_set.resolved.get());
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, bottom_up.data());
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    // GL's first row is the bottom one; images are stored top row first.
    std::vector<std::uint8_t> pixels(bottom_up.size());
    for (int y = 0; y < height; ++y)
        std::memcpy(pixels.data() + size_t(y) * row_bytes, bottom_up.data() + size_t(height - 1 - y) * row_bytes,
                    row_bytes);
    // Blending leaves partial alpha where ImGui drew; the picture itself is opaque.
    for (size_t i = 3; i < pixels.size(); i += 4) pixels[i] = 255;
    return pixels;
}

}  // namespace motex::render
