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

Result<OffscreenTarget> OffscreenTarget::create(int width, int height, int samples) {
    GLint max_size = 0, max_samples = 0;
    glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &max_size);
    glGetIntegerv(GL_MAX_SAMPLES, &max_samples);
    if (width < 1 || height < 1 || width > max_size || height > max_size)
        return make_error("", "expected an image size between 1 and " + std::to_string(max_size) + " pixels, got " +
                                  std::to_string(width) + "x" + std::to_string(height));
    samples = std::clamp(samples, 1, std::max(max_samples, 1));

    OffscreenTarget target;
    target.m_width = width;
    target.m_height = height;
    target.m_depth_renderbuffer = make_renderbuffer();
    GLenum multisampled_status = GL_FRAMEBUFFER_COMPLETE;
    if (samples > 1) {
        target.m_multisampled_framebuffer = make_framebuffer();
        glBindFramebuffer(GL_FRAMEBUFFER, target.m_multisampled_framebuffer.get());
        target.m_color_renderbuffer = make_renderbuffer();
        glBindRenderbuffer(GL_RENDERBUFFER, target.m_color_renderbuffer.get());
        glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_RGBA8, width, height);
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, target.m_color_renderbuffer.get());
        glBindRenderbuffer(GL_RENDERBUFFER, target.m_depth_renderbuffer.get());
        glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_DEPTH24_STENCIL8, width, height);
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, target.m_depth_renderbuffer.get());
        multisampled_status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
    } else {
        glBindRenderbuffer(GL_RENDERBUFFER, target.m_depth_renderbuffer.get());
        glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH24_STENCIL8, width, height);
    }
    glBindRenderbuffer(GL_RENDERBUFFER, 0);

    target.m_resolved_texture = make_render_texture(GL_RGBA8, width, height, GL_RGBA, GL_UNSIGNED_BYTE);
    target.m_resolved_framebuffer = make_framebuffer();
    glBindFramebuffer(GL_FRAMEBUFFER, target.m_resolved_framebuffer.get());
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, target.m_resolved_texture.get(), 0);
    // Single-sampled, the frame is drawn straight into the texture: there is nothing to resolve.
    if (samples == 1)
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, target.m_depth_renderbuffer.get());
    const GLenum resolved_status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);

    if (multisampled_status != GL_FRAMEBUFFER_COMPLETE || resolved_status != GL_FRAMEBUFFER_COMPLETE)
        return make_error("", "expected a complete offscreen framebuffer of " + std::to_string(width) + "x" +
                                  std::to_string(height) + " pixels; the driver refused it");
    if (std::string errors = take_gl_errors("creating the offscreen framebuffer"); !errors.empty())
        return make_error("", errors);
    return target;
}

void OffscreenTarget::begin_frame(const glm::vec3& clear_color) {
    glBindFramebuffer(GL_FRAMEBUFFER, drawn_framebuffer());
    glViewport(0, 0, m_width, m_height);
    clear_colour_only(clear_color);
}

void OffscreenTarget::resolve() {
    if (!m_multisampled_framebuffer) return;
    glBindFramebuffer(GL_READ_FRAMEBUFFER, m_multisampled_framebuffer.get());
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, m_resolved_framebuffer.get());
    glBlitFramebuffer(0, 0, m_width, m_height, 0, 0, m_width, m_height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

std::vector<std::uint8_t> OffscreenTarget::read_rgba8() {
    resolve();
    const size_t row_bytes = size_t(m_width) * 4;
    std::vector<std::uint8_t> bottom_up(row_bytes * size_t(m_height));
    glBindFramebuffer(GL_READ_FRAMEBUFFER, m_resolved_framebuffer.get());
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, m_width, m_height, GL_RGBA, GL_UNSIGNED_BYTE, bottom_up.data());
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    // GL's first row is the bottom one; images are stored top row first.
    std::vector<std::uint8_t> pixels(bottom_up.size());
    for (int y = 0; y < m_height; ++y)
        std::memcpy(pixels.data() + size_t(y) * row_bytes, bottom_up.data() + size_t(m_height - 1 - y) * row_bytes, row_bytes);
    // Blending leaves partial alpha where ImGui drew; the picture itself is opaque.
    for (size_t i = 3; i < pixels.size(); i += 4) pixels[i] = 255;
    return pixels;
}

}  // namespace motex::render
