#include "render/scene_target.h"

#include <GL/gl.h>
#include <GL/glext.h>

#include <algorithm>
#include <utility>

namespace motex::render {

Status SceneTarget::prepare(int width, int height, int samples) {
    GLint max_size = 0, max_samples = 0;
    glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &max_size);
    glGetIntegerv(GL_MAX_SAMPLES, &max_samples);
    width = std::clamp(width, 1, std::max(max_size, 1));
    height = std::clamp(height, 1, std::max(max_size, 1));
    samples = std::clamp(samples, 1, std::max(max_samples, 1));
    if (!empty() && width == m_set.width && height == m_set.height && samples == m_set.samples) return Ok{};
    m_set = FramebufferSet{};  // the old one's memory goes before the new one's is asked for
    Result<FramebufferSet> set = make_framebuffer_set(width, height, samples, "the 3D view");
    if (!set) return set.error();
    m_set = std::move(set).value();
    return Ok{};
}

void SceneTarget::begin() {
    GLint outer_framebuffer = 0;
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &outer_framebuffer);
    m_outer_framebuffer = GLuint(outer_framebuffer);
    glBindFramebuffer(GL_FRAMEBUFFER, m_set.drawn());
    glViewport(0, 0, m_set.width, m_set.height);
    glDisable(GL_SCISSOR_TEST);
    // The scene's backdrop covers every pixel; the clear only has to reset depth (and lets a
    // tiled rasterizer skip loading the old samples).
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
}

void SceneTarget::resolve() {
    glDisable(GL_SCISSOR_TEST);  // a blit is clipped by it
    m_set.resolve_samples();
    glBindFramebuffer(GL_FRAMEBUFFER, m_outer_framebuffer);
}

void SceneTarget::composite(const ViewRect& rect) const {
    if (empty() || rect.width <= 0 || rect.height <= 0) return;
    GLint draw_framebuffer = 0;
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &draw_framebuffer);
    glDisable(GL_SCISSOR_TEST);  // a blit is clipped by it
    glBindFramebuffer(GL_READ_FRAMEBUFFER, m_set.resolved.get());
    const bool same_size = rect.width == m_set.width && rect.height == m_set.height;
    glBlitFramebuffer(0, 0, m_set.width, m_set.height, rect.x, rect.y, rect.x + rect.width, rect.y + rect.height,
                      GL_COLOR_BUFFER_BIT, same_size ? GL_NEAREST : GL_LINEAR);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, GLuint(draw_framebuffer));
}

}  // namespace motex::render
