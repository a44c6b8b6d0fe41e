# motex_core: the engine. No OpenGL, GLFW or ImGui here (STYLE.md rule 1).
file(GLOB_RECURSE MOTEX_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(motex_core STATIC ${MOTEX_CORE_SOURCES})
target_include_directories(motex_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(motex_core
  PUBLIC Eigen3::Eigen glm::glm nlohmann_json::nlohmann_json
  PRIVATE motex_warnings FastFloat::fast_float PkgConfig::STB)
# tinygltf is compiled into core (one translation unit defines its implementation) so the
# sanitizer build instruments it too and no shared library has to be found at run time.
target_compile_definitions(motex_core PRIVATE TINYGLTF_USE_CPP14)
target_compile_definitions(motex_core PUBLIC GLM_FORCE_CTOR_INIT)
