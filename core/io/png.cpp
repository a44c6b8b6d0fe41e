#include "core/io/png.h"

#include <stb_image_write.h>

#include "core/io/atomic_file.h"

namespace motex {

namespace {
void append_bytes(void* context, void* data, int size) {
    static_cast<std::string*>(context)->append(static_cast<const char*>(data), static_cast<std::size_t>(size));
}
}  // namespace

Status write_png(const std::string& path, const std::vector<std::uint8_t>& rgba, int width, int height) {
    if (width <= 0 || height <= 0 ||
        rgba.size() != static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4)
        return make_error(path, "expected " + std::to_string(width) + "x" + std::to_string(height) +
                                    " RGBA pixels for the PNG, got " + std::to_string(rgba.size()) + " bytes");
    std::string png;
    // stb encodes into memory so the bytes reach disk through the one atomic writer.
    if (stbi_write_png_to_func(append_bytes, &png, width, height, 4, rgba.data(), width * 4) == 0 || png.empty())
        return make_error(path, "expected to encode a PNG; stb_image_write failed");
    return write_file_atomic(path, png);
}

}  // namespace motex
