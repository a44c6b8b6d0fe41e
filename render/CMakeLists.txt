# motex_render: every gl* call lives here (STYLE.md rule 12). Core plus OpenGL, no ImGui.
set(OpenGL_GL_PREFERENCE GLVND)
find_package(OpenGL REQUIRED)
file(GLOB MOTEX_RENDER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)

# Shaders are embedded at build time so the app is one self-contained binary that cannot
# fail at run time for a missing or stale shader folder; MOTEX_SHADER_DIR in the
# environment still overrides them for live shader editing (see shader_source.h).
file(GLOB MOTEX_SHADER_FILES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/shaders/*.vert ${PROJECT_SOURCE_DIR}/shaders/*.frag)
set(MOTEX_EMBEDDED_SHADERS ${CMAKE_CURRENT_BINARY_DIR}/embedded_shaders.cpp)
add_custom_command(
  OUTPUT ${MOTEX_EMBEDDED_SHADERS}
  COMMAND ${CMAKE_COMMAND} -DSHADER_DIR=${PROJECT_SOURCE_DIR}/shaders -DOUTPUT=${MOTEX_EMBEDDED_SHADERS}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_shaders.cmake
  DEPENDS ${MOTEX_SHADER_FILES} ${CMAKE_CURRENT_SOURCE_DIR}/embed_shaders.cmake
  COMMENT "Embedding shaders")

add_library(motex_render STATIC ${MOTEX_RENDER_SOURCES} ${MOTEX_EMBEDDED_SHADERS})
target_link_libraries(motex_render PUBLIC motex_core OpenGL::GL PRIVATE motex_warnings)
# Mesa's libGL exports every core-profile entry point, so no loader library is needed.
target_compile_definitions(motex_render PUBLIC GL_GLEXT_PROTOTYPES)
