# motex: the GUI app (GLFW window, Dear ImGui panels) over the editing model (app/model), render and core.
find_package(glfw3 3.3 REQUIRED)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)

file(GLOB MOTEX_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(motex ${MOTEX_APP_SOURCES})
target_link_libraries(motex PRIVATE motex_app_model motex_render motex_core motex_warnings glfw PkgConfig::IMGUI PkgConfig::STB fmt::fmt)
target_compile_definitions(motex PRIVATE MOTEX_ASSET_DIR="${PROJECT_SOURCE_DIR}/assets")
