find_package(Catch2 2 REQUIRED)

set(MOTEX_TEST_DEFINITIONS
  MOTEX_MOCAP_DIR="${MOTEX_MOCAP_DIR}"
  MOTEX_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  MOTEX_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  MOTEX_BUILD_DIR="${PROJECT_BINARY_DIR}"
  MOTEX_VALIDATOR_DIR="${PROJECT_BINARY_DIR}/gltf-validator"
  MOTEX_CLI_PATH="$<TARGET_FILE:motex-cli>")
if(MOTEX_SANITIZE)
  list(APPEND MOTEX_TEST_DEFINITIONS MOTEX_SANITIZED)  # tests whose figures instrumentation changes
endif()

# One Catch2 main and the shared helpers, compiled once for every test executable.
add_library(motex_catch_main OBJECT catch_main.cpp support.cpp)
target_link_libraries(motex_catch_main PUBLIC Catch2::Catch2 PkgConfig::STB PRIVATE motex_warnings)
target_compile_definitions(motex_catch_main PRIVATE ${MOTEX_TEST_DEFINITIONS})

# Unit tests of the app's editing model (app/model, no window) need motex_app_model, which
# exists only when the app is built.
set(MOTEX_APP_MODEL_TESTS test_command_stack test_app_settings test_open_files test_viewport_overlays_model
  test_settings_table)

# tests/test_<unit>.cpp: one executable per core unit (STYLE.md rule 10).
file(GLOB MOTEX_CORE_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
foreach(source ${MOTEX_CORE_TESTS})
  get_filename_component(name ${source} NAME_WE)
  if(name IN_LIST MOTEX_APP_MODEL_TESTS AND NOT TARGET motex_app_model)
    continue()
  endif()
  add_executable(${name} ${source} $<TARGET_OBJECTS:motex_catch_main>)
  if(name IN_LIST MOTEX_APP_MODEL_TESTS)
    target_link_libraries(${name} PRIVATE motex_app_model)
  endif()
  target_link_libraries(${name} PRIVATE motex_core motex_warnings Catch2::Catch2 PkgConfig::STB)
  target_compile_definitions(${name} PRIVATE ${MOTEX_TEST_DEFINITIONS})
  if(name MATCHES "^test_cli|^test_settings_table")
    add_dependencies(${name} motex-cli)  # these run the command-line tool
  endif()
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  add_test(NAME ${name} COMMAND ${name})
endforeach()

# test_fuzz_regressions also replays the project-file findings: it needs the project parser of
# the app's editing model (no GL), compiled in when the app (and motex_app_model) is not built.
if(TARGET test_fuzz_regressions)
  if(TARGET motex_app_model)
    target_link_libraries(test_fuzz_regressions PRIVATE motex_app_model)
  else()
    target_sources(test_fuzz_regressions PRIVATE ${PROJECT_SOURCE_DIR}/app/model/project_file.cpp
                   ${PROJECT_SOURCE_DIR}/app/model/document_state.cpp)
  endif()
endif()

# tests/app/test_*.cpp: the renderer and the app, under Xvfb where there is no display.
if(MOTEX_BUILD_APP)
  file(GLOB MOTEX_APP_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/app/test_*.cpp)
  foreach(source ${MOTEX_APP_TESTS})
    get_filename_component(name ${source} NAME_WE)
    add_executable(${name} ${source} $<TARGET_OBJECTS:motex_catch_main>)
    target_link_libraries(${name} PRIVATE motex_core motex_warnings Catch2::Catch2 PkgConfig::STB)
    target_compile_definitions(${name} PRIVATE ${MOTEX_TEST_DEFINITIONS} MOTEX_APP_PATH="$<TARGET_FILE:motex>")
    target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
    add_dependencies(${name} motex)
    add_test(NAME ${name} COMMAND ${name})
  endforeach()
endif()

# libFuzzer targets, one per parser (scripts/fuzz.sh configures a Clang build with MOTEX_FUZZ=ON).
if(MOTEX_FUZZ AND CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  add_subdirectory(fuzz)
endif()

# test_atomic_save SIGKILLs this saver in the middle of its saves.
add_executable(save_loop tools/save_loop.cpp)
target_link_libraries(save_loop PRIVATE motex_core motex_warnings)
if(TARGET test_atomic_save)
  add_dependencies(test_atomic_save save_loop)
  target_compile_definitions(test_atomic_save PRIVATE MOTEX_SAVE_LOOP_PATH="$<TARGET_FILE:save_loop>")
endif()

if(MOTEX_BUILD_BENCH AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()
