#pragma once
// PNG files (plots, screenshots), encoded by stb_image_write and written atomically.
#include <cstdint>
#include <string>
#include <vector>

#include "core/error.h"

namespace motex {

// `rgba` holds width x height RGBA8 pixels, top row first. Fails when the sizes disagree,
// encoding fails, or the file cannot be written (the old file, if any, is then untouched).
Status write_png(const std::string& path, const std::vector<std::uint8_t>& rgba, int width, int height);

}  // namespace motex
