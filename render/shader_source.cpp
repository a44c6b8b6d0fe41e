#include "render/shader_source.h"

#include <cstdlib>

#include "core/io/text_scanner.h"

namespace motex::render {

Result<std::string> shader_source(const std::string& name) {
    if (const char* dir = std::getenv("MOTEX_SHADER_DIR"); dir != nullptr && *dir != '\0') {
        std::string text;
        const std::string path = std::string(dir) + "/" + name;
        if (Status read = read_text_file(path, text, size_t(1) << 20); !read) return read.error();
        return text;
    }
    for (int i = 0; i < detail::kEmbeddedShaderCount; ++i)
        if (name == detail::kEmbeddedShaders[i].name) return std::string(detail::kEmbeddedShaders[i].text);
    return make_error(name, "expected a shader embedded from shaders/, found none of that name");
}

}  // namespace motex::render
