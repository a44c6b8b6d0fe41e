#pragma once
// A linked GLSL program built from two files of shaders/ (see shader_source.h).
#include <glm/glm.hpp>
#include <string>

#include "core/error.h"
#include "render/gl_handle.h"

namespace motex::render {

class ShaderProgram {
public:
    ShaderProgram() = default;  // move-only (it owns a GlProgram)

    // Compiles and links; the error carries the shader's file name and the driver's log.
    // Needs a current GL context.
    static Result<ShaderProgram> build(const std::string& vertex_name, const std::string& fragment_name);

    void use() const;
    // Setters act on the program in use; unknown names (optimized-out uniforms) are ignored.
    void set(const char* name, int value) const;
    void set(const char* name, float value) const;
    void set(const char* name, const glm::vec2& value) const;
    void set(const char* name, const glm::vec3& value) const;
    void set(const char* name, const glm::vec4& value) const;
    void set(const char* name, const glm::mat4& value) const;
    void set_array(const char* name, const glm::vec4* values, int count) const;

private:
    explicit ShaderProgram(unsigned int program) : m_program(program) {}
    int location(const char* name) const;

    GlProgram m_program;
};

}  // namespace motex::render
