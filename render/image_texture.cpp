#include "render/image_texture.h"

#include <GL/gl.h>
#include <GL/glext.h>

#include <string>

namespace motex::render {

int ImageTexture::max_side() {
    GLint side = 0;
    glGetIntegerv(GL_MAX_TEXTURE_SIZE, &side);
    return side;
}

Status ImageTexture::upload(const std::vector<std::uint8_t>& rgba, int width, int height) {
    if (width < 1 || height < 1 || rgba.size() != std::size_t(width) * std::size_t(height) * 4)
        return make_error("", "expected " + std::to_string(width) + "x" + std::to_string(height) + " RGBA pixels");
    const int side = max_side();
    if (width > side || height > side)
        return make_error("", "expected a plot of at most " + std::to_string(side) + " pixels a side, got " +
                                  std::to_string(width) + "x" + std::to_string(height));
    if (!m_texture) m_texture = make_texture();
    GLint previous = 0;
    glGetIntegerv(GL_TEXTURE_BINDING_2D, &previous);
    glBindTexture(GL_TEXTURE_2D, m_texture.get());
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    GLint alignment = 4;
    glGetIntegerv(GL_UNPACK_ALIGNMENT, &alignment);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, width, height, 0, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
    glPixelStorei(GL_UNPACK_ALIGNMENT, alignment);
    glBindTexture(GL_TEXTURE_2D, GLuint(previous));
    m_width = width;
    m_height = height;
    return Ok{};
}

void ImageTexture::clear() {
    m_texture.reset();
    m_width = m_height = 0;
}

}  // namespace motex::render
