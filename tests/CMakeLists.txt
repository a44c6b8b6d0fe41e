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

# Every test carries one label (README, "Tests"): core (the engine and the app's editing model,
# no display), cli (runs motex-cli), app (opens windows: needs a display or Xvfb and OpenGL).
# So `ctest -L core` runs anywhere.

# tests/test_<unit>.cpp: one executable per unit of core or of the app's editing model
# (STYLE.md rule 10); the model links into all of them, it is a static library.
file(GLOB MOTEX_CORE_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
foreach(source ${MOTEX_CORE_TESTS})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source} $<TARGET_OBJECTS:motex_catch_main>)
  target_link_libraries(${name} PRIVATE motex_app_model motex_core motex_warnings Catch2::Catch2 PkgConfig::STB)
  target_compile_definitions(${name} PRIVATE ${MOTEX_TEST_DEFINITIONS})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  add_test(NAME ${name} COMMAND ${name})
  if(name MATCHES "^test_cli|^test_settings_table")
    add_dependencies(${name} motex-cli)  # these run the command-line tool
    set_tests_properties(${name} PROPERTIES LABELS cli)
  else()
    set_tests_properties(${name} PROPERTIES LABELS core)
  endif()
endforeach()

# No layer includes one above it (core < render < app; analysis < synth; the model has no GUI).
add_test(NAME test_layering COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_layering.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(test_layering PROPERTIES LABELS core)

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
    set_tests_properties(${name} PROPERTIES LABELS app)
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
