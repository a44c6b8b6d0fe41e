# motex: the GUI app (GLFW window, Dear ImGui panels) over render and core.
find_package(glfw3 3.3 REQUIRED)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)

# The editing model (document state, commands and undo, project files, autosave, scripts):
# no GL, GLFW or ImGui, so tests/test_command_stack.cpp links it without a window.
file(GLOB MOTEX_APP_MODEL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/model/*.cpp)
add_library(motex_app_model STATIC ${MOTEX_APP_MODEL_SOURCES})
find_package(Threads REQUIRED)
target_link_libraries(motex_app_model PUBLIC motex_core Threads::Threads PRIVATE motex_warnings)

file(GLOB MOTEX_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(motex ${MOTEX_APP_SOURCES})
target_link_libraries(motex PRIVATE motex_app_model motex_render motex_core motex_warnings glfw PkgConfig::IMGUI PkgConfig::STB fmt::fmt)
target_compile_definitions(motex PRIVATE MOTEX_ASSET_DIR="${PROJECT_SOURCE_DIR}/assets")
