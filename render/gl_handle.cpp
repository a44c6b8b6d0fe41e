#include "render/gl_handle.h"

#include <GL/gl.h>
#include <GL/glext.h>

#include <algorithm>

namespace motex::render {

namespace detail {
void delete_buffer(unsigned int name) { glDeleteBuffers(1, &name); }
void delete_vertex_array(unsigned int name) { glDeleteVertexArrays(1, &name); }
void delete_texture(unsigned int name) { glDeleteTextures(1, &name); }
void delete_framebuffer(unsigned int name) { glDeleteFramebuffers(1, &name); }
void delete_renderbuffer(unsigned int name) { glDeleteRenderbuffers(1, &name); }
void delete_program(unsigned int name) { glDeleteProgram(name); }
}  // namespace detail

namespace {
template <typename Handle, void (*Generate)(GLsizei, GLuint*)>
Handle generated() {
    GLuint name = 0;
    Generate(1, &name);
    return Handle(name);
}
}  // namespace

GlBuffer make_buffer() { return generated<GlBuffer, glGenBuffers>(); }
GlVertexArray make_vertex_array() { return generated<GlVertexArray, glGenVertexArrays>(); }
GlTexture make_texture() { return generated<GlTexture, glGenTextures>(); }
GlFramebuffer make_framebuffer() { return generated<GlFramebuffer, glGenFramebuffers>(); }
GlRenderbuffer make_renderbuffer() { return generated<GlRenderbuffer, glGenRenderbuffers>(); }

GlTexture make_render_texture(int internal_format, int width, int height, unsigned int format, unsigned int type) {
    GlTexture texture = make_texture();
    glBindTexture(GL_TEXTURE_2D, texture.get());
    glTexImage2D(GL_TEXTURE_2D, 0, internal_format, width, height, 0, format, type, nullptr);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glBindTexture(GL_TEXTURE_2D, 0);
    return texture;
}

void upload_array_buffer(const GlBuffer& buffer, std::size_t& capacity_bytes, const void* data, std::size_t bytes) {
    glBindBuffer(GL_ARRAY_BUFFER, buffer.get());
    if (bytes > capacity_bytes) {
        capacity_bytes = std::max(bytes, 2 * capacity_bytes);
        glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(capacity_bytes), nullptr, GL_STREAM_DRAW);
    }
    if (bytes > 0) glBufferSubData(GL_ARRAY_BUFFER, 0, GLsizeiptr(bytes), data);
}

}  // namespace motex::render
