#pragma once
// One owner for every GL object name (buffer, vertex array, texture, framebuffer, renderbuffer,
// program): move-only, deletes its object when destroyed or reset. The renderers hold these
// instead of raw names, so none of them writes its own destructor or move operations.
// Destroying a non-empty handle needs the context that created it to be current.
#include <cstddef>
#include <utility>

namespace motex::render {

namespace detail {
// Each deletes one object of its kind (defined in gl_handle.cpp, so this header needs no GL).
void delete_buffer(unsigned int name);
void delete_vertex_array(unsigned int name);
void delete_texture(unsigned int name);
void delete_framebuffer(unsigned int name);
void delete_renderbuffer(unsigned int name);
void delete_program(unsigned int name);
}  // namespace detail

// Owns one GL name (0 = none) and deletes it with `Delete`.
template <void (*Delete)(unsigned int)>
class GlHandle {
public:
    GlHandle() = default;
    explicit GlHandle(unsigned int name) : m_name(name) {}
    ~GlHandle() { reset(); }
    GlHandle(GlHandle&& other) noexcept : m_name(std::exchange(other.m_name, 0u)) {}
    GlHandle& operator=(GlHandle&& other) noexcept {
        if (this != &other) reset(std::exchange(other.m_name, 0u));
        return *this;
    }
    GlHandle(const GlHandle&) = delete;
    GlHandle& operator=(const GlHandle&) = delete;

    unsigned int get() const { return m_name; }
    explicit operator bool() const { return m_name != 0; }
    // Deletes the object held (if any) and takes `name` over.
    void reset(unsigned int name = 0) {
        if (m_name != 0) Delete(m_name);
        m_name = name;
    }

private:
    unsigned int m_name = 0;
};

using GlBuffer = GlHandle<&detail::delete_buffer>;
using GlVertexArray = GlHandle<&detail::delete_vertex_array>;
using GlTexture = GlHandle<&detail::delete_texture>;
using GlFramebuffer = GlHandle<&detail::delete_framebuffer>;
using GlRenderbuffer = GlHandle<&detail::delete_renderbuffer>;
using GlProgram = GlHandle<&detail::delete_program>;

// A new object of each kind (glGen*), needing a current context.
GlBuffer make_buffer();
GlVertexArray make_vertex_array();
GlTexture make_texture();
GlFramebuffer make_framebuffer();
GlRenderbuffer make_renderbuffer();
// A width x height 2D texture with storage of `internal_format` (no pixels given), linear
// filtering and clamped edges: what a pass renders into and a later one samples. Leaves no
// texture bound.
GlTexture make_render_texture(int internal_format, int width, int height, unsigned int format, unsigned int type);

// Binds `buffer` as GL_ARRAY_BUFFER and copies `bytes` of `data` into its start. Its storage
// (`capacity_bytes`, 0 for a new buffer) is re-allocated only when too small, to twice the
// size, so the per-frame uploads of steady frames allocate nothing.
void upload_array_buffer(const GlBuffer& buffer, std::size_t& capacity_bytes, const void* data, std::size_t bytes);

}  // namespace motex::render
