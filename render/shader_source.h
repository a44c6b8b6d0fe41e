#pragma once
// Where shader text comes from. The files in shaders/ are embedded into the binary at build
// time (render/embed_shaders.cmake), so the app never depends on the source tree at run time;
// setting MOTEX_SHADER_DIR in the environment reads them from that folder instead, which
// lets a developer edit GLSL and restart without rebuilding.
#include <string>

#include "core/error.h"

namespace motex::render {

namespace detail {
struct EmbeddedShader {
    const char* name;  // file name inside shaders/, e.g. "lit.frag"
    const char* text;
};
extern const EmbeddedShader kEmbeddedShaders[];
extern const int kEmbeddedShaderCount;
}  // namespace detail

// The text of shaders/<name>. Fails when the name is unknown or the override file is unreadable.
Result<std::string> shader_source(const std::string& name);

}  // namespace motex::render
