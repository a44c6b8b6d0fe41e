cmake_minimum_required(VERSION 3.20)
project(motex VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

# Several build trees (normal, sanitizer) compile the same sources: ccache shares the work.
find_program(MOTEX_CCACHE ccache)
if(MOTEX_CCACHE)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${MOTEX_CCACHE})
endif()

option(MOTEX_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(MOTEX_WERROR "Treat warnings as errors in motex's own targets" ON)
option(MOTEX_BUILD_APP "Build the GUI app and the renderer" ON)
option(MOTEX_BUILD_TESTS "Build the tests" ON)
option(MOTEX_BUILD_BENCH "Build the benchmarks of tests/bench (with the tests)" ON)
option(MOTEX_NATIVE "Compile for this machine's CPU (AVX2/AVX-512 where it has them): the pixel search runs about 2x faster" ON)
option(MOTEX_FUZZ "Build the libFuzzer targets in tests/fuzz (Clang only; scripts/fuzz.sh)" OFF)

# -march=native, with a define naming what it expands to on this CPU (the compiler's own
# expansion, hashed): ccache, which sees only "-march=native", then tells objects built for
# different CPUs apart. Global, so every translation unit sees the same Eigen code paths.
if(MOTEX_NATIVE AND NOT MOTEX_FUZZ AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -march=native -E -v -x c++ /dev/null
                  OUTPUT_QUIET ERROR_VARIABLE MOTEX_NATIVE_EXPANSION)
  string(REGEX MATCH "cc1plus[^\n]*" MOTEX_NATIVE_LINE "${MOTEX_NATIVE_EXPANSION}")
  string(REGEX REPLACE "-dumpbase[^\n]*" "" MOTEX_NATIVE_LINE "${MOTEX_NATIVE_LINE}")
  string(MD5 MOTEX_NATIVE_ID "${MOTEX_NATIVE_LINE}")
  message(STATUS "motex: compiling for this CPU (-march=native, ${MOTEX_NATIVE_ID})")
  add_compile_options(-march=native -DMOTEX_NATIVE_CPU=${MOTEX_NATIVE_ID})
endif()

# Where the shared real mocap files live (tests and benchmarks read them in place).
set(MOTEX_MOCAP_DIR "${CMAKE_SOURCE_DIR}/../shared/mocap" CACHE PATH "Folder of the shared real mocap files")

# Flags for motex's own targets only; third-party headers are included as SYSTEM.
add_library(motex_warnings INTERFACE)
target_compile_options(motex_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor)
if(MOTEX_WERROR)
  target_compile_options(motex_warnings INTERFACE -Werror)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    # At -O3 (Release) GCC 12 reports out-of-bounds and overlapping copies inside libstdc++'s
    # own string and vector code that are not there (GCC bugs 105329, 105651); they stay
    # warnings, so a Release build is not refused for them.
    target_compile_options(motex_warnings INTERFACE -Wno-error=array-bounds -Wno-error=restrict
                           -Wno-error=stringop-overflow -Wno-error=stringop-overread)
  endif()
endif()
if(MOTEX_SANITIZE)
  # GCC's flow analysis reports false maybe-uninitialized warnings in instrumented code
  # (std::regex inside catch.hpp), so that one warning is off in the sanitizer build.
  target_compile_options(motex_warnings INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer
                         -fno-sanitize-recover=undefined -Wno-maybe-uninitialized)
  target_link_options(motex_warnings INTERFACE -fsanitize=address,undefined)
endif()

# Fuzzing instruments everything (core included) for coverage, ASan and UBSan; only the
# fuzz targets themselves link libFuzzer's main (tests/fuzz/CMakeLists.txt).
if(MOTEX_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "MOTEX_FUZZ=ON needs Clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++-14")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(glm REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(FastFloat REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)

add_subdirectory(core)
add_subdirectory(app/model)
add_subdirectory(app/cli)
if(MOTEX_BUILD_APP)
  add_subdirectory(render)
  add_subdirectory(app)
endif()
if(MOTEX_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
