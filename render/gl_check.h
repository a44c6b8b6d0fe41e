#pragma once
// The debug check of GL errors (STYLE.md rule 12). Renderers call it after each pass; the
// app shows or prints what it returns, so a broken GL call is reported, never silent.
#include <string>

namespace motex::render {

// Drains the GL error queue. Empty when there was no error; otherwise
// "GL error GL_INVALID_OPERATION (0x0502) after <where>" (several joined by "; ").
std::string take_gl_errors(const char* where);

// "renderer / version" of the current context, for logs and benchmark reports.
std::string gl_context_summary();

}  // namespace motex::render
