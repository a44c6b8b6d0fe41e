#pragma once
// A 2D RGBA8 texture for plots (frame image, heatmap) that ImGui draws with ImGui::Image:
// uploaded once per document change, sampled with nearest filtering so each cell keeps its
// exact colour.
#include <cstdint>
#include <vector>

#include "core/error.h"
#include "render/gl_handle.h"

namespace motex::render {

class ImageTexture {
public:
    ImageTexture() = default;  // move-only (it owns a GlTexture)

    // Replaces the contents with width x height RGBA8 pixels (top row first; the texture's
    // first row is the top). Fails, keeping the old contents, when the sizes disagree or a
    // side exceeds GL_MAX_TEXTURE_SIZE (max_side()).
    Status upload(const std::vector<std::uint8_t>& rgba, int width, int height);
    // Frees the texture (valid() becomes false).
    void clear();

    bool valid() const { return bool(m_texture); }
    unsigned int id() const { return m_texture.get(); }
    int width() const { return m_width; }
    int height() const { return m_height; }
    // The driver's largest texture side (needs a current context).
    static int max_side();

private:
    GlTexture m_texture;
    int m_width = 0;
    int m_height = 0;
};

}  // namespace motex::render
