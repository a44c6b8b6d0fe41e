# motex-cli: a thin command-line layer over core (no OpenGL).
file(GLOB MOTEX_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(motex-cli ${MOTEX_CLI_SOURCES})
target_link_libraries(motex-cli PRIVATE motex_core motex_warnings CLI11::CLI11 fmt::fmt)
