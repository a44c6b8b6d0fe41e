# motex_app_model: the app's editing model (document state, commands and undo, project files,
# autosave, scripts). No GL, GLFW or ImGui (tests/check_layering.sh), so it is built with or
# without the GUI app and its tests need no window.
file(GLOB MOTEX_APP_MODEL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(motex_app_model STATIC ${MOTEX_APP_MODEL_SOURCES})
find_package(Threads REQUIRED)
target_link_libraries(motex_app_model PUBLIC motex_core Threads::Threads PRIVATE motex_warnings)
