# Benchmarks: plain executables, not registered with ctest (they measure, they do not judge).
add_executable(bench_synth bench_synth.cpp)
target_link_libraries(bench_synth PRIVATE motex_core motex_warnings)
target_compile_definitions(bench_synth PRIVATE MOTEX_MOCAP_DIR="${MOTEX_MOCAP_DIR}")
add_executable(bench_patch bench_patch.cpp)
target_link_libraries(bench_patch PRIVATE motex_core motex_warnings)
target_compile_definitions(bench_patch PRIVATE MOTEX_MOCAP_DIR="${MOTEX_MOCAP_DIR}")
add_executable(bench_memory bench_memory.cpp)
target_link_libraries(bench_memory PRIVATE motex_core motex_warnings)
target_compile_definitions(bench_memory PRIVATE MOTEX_MOCAP_DIR="${MOTEX_MOCAP_DIR}")
# Figures: print tables of measured quantities for the README (nothing asserted).
add_executable(figures_metrics figures_metrics.cpp)
target_link_libraries(figures_metrics PRIVATE motex_core motex_warnings)
target_compile_definitions(figures_metrics PRIVATE MOTEX_MOCAP_DIR="${MOTEX_MOCAP_DIR}")
