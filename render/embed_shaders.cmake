# Writes a C++ source holding every shader file as a string (run by render/CMakeLists.txt
# at build time, so editing a shader rebuilds the app). Inputs: SHADER_DIR, OUTPUT.
file(GLOB shader_files RELATIVE ${SHADER_DIR} ${SHADER_DIR}/*.vert ${SHADER_DIR}/*.frag)
list(SORT shader_files)
list(LENGTH shader_files count)
set(entries "")
foreach(name ${shader_files})
  file(READ ${SHADER_DIR}/${name} text)
  string(APPEND entries "    {\"${name}\", R\"motex_glsl(${text})motex_glsl\"},\n")
endforeach()
set(content "// Generated from shaders/ by render/embed_shaders.cmake; do not edit.\n#include \"render/shader_source.h\"\n\nnamespace motex::render::detail {\n\nconst EmbeddedShader kEmbeddedShaders[] = {\n${entries}};\nconst int kEmbeddedShaderCount = ${count};\n\n}  // namespace motex::render::detail\n")
# Only touch the output when it changes, so an unrelated rebuild does not recompile it.
set(previous "")
if(EXISTS ${OUTPUT})
  file(READ ${OUTPUT} previous)
endif()
if(NOT previous STREQUAL content)
  file(WRITE ${OUTPUT} "${content}")
endif()
