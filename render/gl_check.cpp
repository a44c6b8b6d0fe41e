#include "render/gl_check.h"

#include <GL/gl.h>
#include <GL/glext.h>

#include <cstdio>

namespace motex::render {

namespace {
const char* gl_error_name(GLenum error) {
    switch (error) {
        case GL_INVALID_ENUM:
            return "GL_INVALID_ENUM";
        case GL_INVALID_VALUE:
            return "GL_INVALID_VALUE";
        case GL_INVALID_OPERATION:
            return "GL_INVALID_OPERATION";
        case GL_INVALID_FRAMEBUFFER_OPERATION:
            return "GL_INVALID_FRAMEBUFFER_OPERATION";
        case GL_OUT_OF_MEMORY:
            return "GL_OUT_OF_MEMORY";
        default:
            return "unknown GL error";
    }
}
}  // namespace

std::string take_gl_errors(const char* where) {
    std::string report;
    // Bounded: a lost context can report errors forever.
    for (int i = 0; i < 16; ++i) {
        const GLenum error = glGetError();
        if (error == GL_NO_ERROR) break;
        char code[16];
        std::snprintf(code, sizeof code, "0x%04X", error);
        if (!report.empty()) report += "; ";
        report += std::string("GL error ") + gl_error_name(error) + " (" + code + ") after " + where;
    }
    return report;
}

std::string gl_context_summary() {
    const auto text = [](GLenum name) {
        const GLubyte* s = glGetString(name);
        return s ? std::string(reinterpret_cast<const char*>(s)) : std::string("?");
    };
    return text(GL_RENDERER) + " / OpenGL " + text(GL_VERSION);
}

}  // namespace motex::render
