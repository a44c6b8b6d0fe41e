# libFuzzer targets, one per parser (issue 5). Built only with MOTEX_FUZZ=ON and Clang; the
# top-level CMakeLists instruments every target for coverage, ASan and UBSan, and these
# executables link libFuzzer's main. Run them with scripts/fuzz.sh.

# The project file parser lives in the app's editing model; its two sources need no GL, so
# they are compiled here and the fuzz build can leave the app out (MOTEX_BUILD_APP=OFF).
add_library(motex_fuzz_project_model STATIC
  ${PROJECT_SOURCE_DIR}/app/model/project_file.cpp
  ${PROJECT_SOURCE_DIR}/app/model/document_state.cpp)
target_link_libraries(motex_fuzz_project_model PUBLIC motex_core PRIVATE motex_warnings)

set(MOTEX_FUZZ_TARGETS fuzz_bvh fuzz_asf fuzz_amc fuzz_gltf fuzz_project fuzz_numbers)
foreach(name ${MOTEX_FUZZ_TARGETS})
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE motex_core motex_warnings)
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(${name} PRIVATE MOTEX_MOCAP_DIR="${MOTEX_MOCAP_DIR}")
endforeach()
target_link_libraries(fuzz_project PRIVATE motex_fuzz_project_model)
target_link_libraries(fuzz_numbers PRIVATE motex_fuzz_project_model)

# Every target at once: `make fuzz_targets`.
add_custom_target(fuzz_targets DEPENDS ${MOTEX_FUZZ_TARGETS})
