#include "render/shader_program.h"

#include <GL/gl.h>
#include <GL/glext.h>

#include <glm/gtc/type_ptr.hpp>

#include "render/shader_source.h"

namespace motex::render {

namespace {

std::string info_log(GLuint object, bool is_program) {
    GLint length = 0;
    if (is_program)
        glGetProgramiv(object, GL_INFO_LOG_LENGTH, &length);
    else
        glGetShaderiv(object, GL_INFO_LOG_LENGTH, &length);
    std::string log(size_t(length > 0 ? length : 1), '\0');
    if (is_program)
        glGetProgramInfoLog(object, length, nullptr, log.data());
    else
        glGetShaderInfoLog(object, length, nullptr, log.data());
    while (!log.empty() && (log.back() == '\0' || log.back() == '\n')) log.pop_back();
    return log;
}

Result<GLuint> compile(GLenum stage, const std::string& name) {
    Result<std::string> source = shader_source(name);
    if (!source) return source.error();
    const GLuint shader = glCreateShader(stage);
    const char* text = source->c_str();
    glShaderSource(shader, 1, &text, nullptr);
    glCompileShader(shader);
    GLint compiled = GL_FALSE;
    glGetShaderiv(shader, GL_COMPILE_STATUS, &compiled);
    if (compiled != GL_TRUE) {
        std::string log = info_log(shader, false);
        glDeleteShader(shader);
        return make_error(name, "expected GLSL that compiles: " + log);
    }
    return shader;
}

}  // namespace

Result<ShaderProgram> ShaderProgram::build(const std::string& vertex_name, const std::string& fragment_name) {
    Result<GLuint> vertex = compile(GL_VERTEX_SHADER, vertex_name);
    if (!vertex) return vertex.error();
    Result<GLuint> fragment = compile(GL_FRAGMENT_SHADER, fragment_name);
    if (!fragment) {
        glDeleteShader(*vertex);
        return fragment.error();
    }
    const GLuint program = glCreateProgram();
    glAttachShader(program, *vertex);
    glAttachShader(program, *fragment);
    glLinkProgram(program);
    glDeleteShader(*vertex);
    glDeleteShader(*fragment);
    GLint linked = GL_FALSE;
    glGetProgramiv(program, GL_LINK_STATUS, &linked);
    if (linked != GL_TRUE) {
        std::string log = info_log(program, true);
        glDeleteProgram(program);
        return make_error(vertex_name + " + " + fragment_name, "expected shaders that link: " + log);
    }
    return ShaderProgram(program);
}

void ShaderProgram::use() const { glUseProgram(m_program.get()); }
int ShaderProgram::location(const char* name) const { return glGetUniformLocation(m_program.get(), name); }
void ShaderProgram::set(const char* name, int value) const { glUniform1i(location(name), value); }
void ShaderProgram::set(const char* name, float value) const { glUniform1f(location(name), value); }
void ShaderProgram::set(const char* name, const glm::vec2& value) const {
    glUniform2fv(location(name), 1, glm::value_ptr(value));
}
void ShaderProgram::set(const char* name, const glm::vec3& value) const {
    glUniform3fv(location(name), 1, glm::value_ptr(value));
}
void ShaderProgram::set(const char* name, const glm::vec4& value) const {
    glUniform4fv(location(name), 1, glm::value_ptr(value));
}
void ShaderProgram::set(const char* name, const glm::mat4& value) const {
    glUniformMatrix4fv(location(name), 1, GL_FALSE, glm::value_ptr(value));
}
void ShaderProgram::set_array(const char* name, const glm::vec4* values, int count) const {
    if (count > 0) glUniform4fv(location(name), count, glm::value_ptr(values[0]));
}

}  // namespace motex::render
