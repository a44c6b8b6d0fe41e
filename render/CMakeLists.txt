# motex_render: every gl* call lives here (STYLE.md rule 12). Core plus OpenGL, no ImGui.
set(OpenGL_GL_PREFERENCE GLVND)
find_package(OpenGL REQUIRED)
file(GLOB MOTEX_RENDER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(motex_render STATIC ${MOTEX_RENDER_SOURCES})
target_link_libraries(motex_render PUBLIC motex_core OpenGL::GL PRIVATE motex_warnings)
# Mesa's libGL exports every core-profile entry point, so no loader library is needed.
target_compile_definitions(motex_render PUBLIC GL_GLEXT_PROTOTYPES)
target_compile_definitions(motex_render PRIVATE MOTEX_SHADER_DIR="${PROJECT_SOURCE_DIR}/shaders")
