# Benchmarks: programs that measure (never tests, see docs/PERFORMANCE.md). Configure with
# -DKS_NATIVE=ON for figures comparable to the ones recorded there.
get_filename_component(KS_BENCH_MOCAP "${CMAKE_SOURCE_DIR}/../shared/mocap" ABSOLUTE)
add_executable(posture_benchmark posture_benchmark.cpp)
target_link_libraries(posture_benchmark PRIVATE kinesphere_core)
target_compile_definitions(posture_benchmark PRIVATE KS_SHARED_MOCAP="${KS_BENCH_MOCAP}")

add_executable(graph_benchmark graph_benchmark.cpp)
target_link_libraries(graph_benchmark PRIVATE kinesphere_core)
target_compile_definitions(graph_benchmark PRIVATE KS_SHARED_MOCAP="${KS_BENCH_MOCAP}")

add_executable(heatmap_benchmark heatmap_benchmark.cpp)
target_link_libraries(heatmap_benchmark PRIVATE kinesphere_core)
target_compile_definitions(heatmap_benchmark PRIVATE KS_SHARED_MOCAP="${KS_BENCH_MOCAP}")

add_executable(make_benchmark_library make_benchmark_library.cpp)
target_link_libraries(make_benchmark_library PRIVATE kinesphere_core)
target_compile_definitions(make_benchmark_library PRIVATE KS_SHARED_MOCAP="${KS_BENCH_MOCAP}")
