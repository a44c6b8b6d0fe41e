#include "render/scene_target.h"

#include <GL/gl.h>
#include <GL/glext.h>

#include <algorithm>
#include <string>

#include "render/gl_check.h"

namespace motex::render {

void SceneTarget::release() {
    m_multisampled_framebuffer.reset();
    m_color_renderbuffer.reset();
    m_depth_renderbuffer.reset();
    m_resolved_framebuffer.reset();
    m_resolved_texture.reset();
    m_width = m_height = m_samples = 0;
}

Status SceneTarget::prepare(int width, int height, int samples) {
    GLint max_size = 0, max_samples = 0;
    glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &max_size);
    glGetIntegerv(GL_MAX_SAMPLES, &max_samples);
    width = std::clamp(width, 1, std::max(max_size, 1));
    height = std::clamp(height, 1, std::max(max_size, 1));
    samples = std::clamp(samples, 1, std::max(max_samples, 1));
    if (!empty() && width == m_width && height == m_height && samples == m_samples) return Ok{};
    release();

    GLint outer_framebuffer = 0;
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &outer_framebuffer);
    // One sample is a plain framebuffer drawn straight into the texture: a multisampled
    // renderbuffer asked for 1 sample may get more (Mesa's llvmpipe rounds it up to 4).
    m_depth_renderbuffer = make_renderbuffer();
    glBindRenderbuffer(GL_RENDERBUFFER, m_depth_renderbuffer.get());
    GLenum multisampled_status = GL_FRAMEBUFFER_COMPLETE;
    if (samples > 1) {
        glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_DEPTH24_STENCIL8, width, height);
        m_multisampled_framebuffer = make_framebuffer();
        glBindFramebuffer(GL_FRAMEBUFFER, m_multisampled_framebuffer.get());
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, m_depth_renderbuffer.get());
        m_color_renderbuffer = make_renderbuffer();
        glBindRenderbuffer(GL_RENDERBUFFER, m_color_renderbuffer.get());
        glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_RGBA8, width, height);
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, m_color_renderbuffer.get());
        multisampled_status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
    } else {
        glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH24_STENCIL8, width, height);
    }
    glBindRenderbuffer(GL_RENDERBUFFER, 0);

    m_resolved_texture = make_render_texture(GL_RGBA8, width, height, GL_RGBA, GL_UNSIGNED_BYTE);
    m_resolved_framebuffer = make_framebuffer();
    glBindFramebuffer(GL_FRAMEBUFFER, m_resolved_framebuffer.get());
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, m_resolved_texture.get(), 0);
    if (samples == 1)
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, m_depth_renderbuffer.get());
    const GLenum resolved_status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
    glBindFramebuffer(GL_FRAMEBUFFER, GLuint(outer_framebuffer));

    const std::string errors = take_gl_errors("creating the 3D view's framebuffer");
    if (multisampled_status != GL_FRAMEBUFFER_COMPLETE || resolved_status != GL_FRAMEBUFFER_COMPLETE || !errors.empty()) {
        release();
        return make_error("", "expected a complete framebuffer of " + std::to_string(width) + "x" + std::to_string(height) +
                                  " pixels for the 3D view; the driver refused it" + (errors.empty() ? "" : ": " + errors));
    }
    m_width = width;
    m_height = height;
    m_samples = samples;
    return Ok{};
}

void SceneTarget::begin() {
    GLint outer_framebuffer = 0;
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &outer_framebuffer);
    m_outer_framebuffer = GLuint(outer_framebuffer);
    glBindFramebuffer(GL_FRAMEBUFFER, m_multisampled_framebuffer ? m_multisampled_framebuffer.get() : m_resolved_framebuffer.get());
    glViewport(0, 0, m_width, m_height);
    glDisable(GL_SCISSOR_TEST);
    // The scene's backdrop covers every pixel; the clear only has to reset depth (and lets a
    // tiled rasterizer skip loading the old samples).
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
}

void SceneTarget::resolve() {
    if (!m_multisampled_framebuffer) {  // drawn straight into the texture
        glBindFramebuffer(GL_FRAMEBUFFER, m_outer_framebuffer);
        return;
    }
    glDisable(GL_SCISSOR_TEST);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, m_multisampled_framebuffer.get());
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, m_resolved_framebuffer.get());
    glBlitFramebuffer(0, 0, m_width, m_height, 0, 0, m_width, m_height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    glBindFramebuffer(GL_FRAMEBUFFER, m_outer_framebuffer);
}

void SceneTarget::composite(const ViewRect& rect) const {
    if (empty() || rect.width <= 0 || rect.height <= 0) return;
    GLint draw_framebuffer = 0;
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &draw_framebuffer);
    glDisable(GL_SCISSOR_TEST);  // a blit is clipped by it
    glBindFramebuffer(GL_READ_FRAMEBUFFER, m_resolved_framebuffer.get());
    const bool same_size = rect.width == m_width && rect.height == m_height;
    glBlitFramebuffer(0, 0, m_width, m_height, rect.x, rect.y, rect.x + rect.width, rect.y + rect.height, GL_COLOR_BUFFER_BIT,
                      same_size ? GL_NEAREST : GL_LINEAR);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, GLuint(draw_framebuffer));
}

}  // namespace motex::render
