# libFuzzer targets. They need clang, so they build in a configuration of their own:
#   CC=clang CXX=clang++ cmake -S . -B build/fuzz -G Ninja -DKS_FUZZ=ON -DKS_BUILD_APP=OFF \
#     -DKS_BUILD_TESTS=OFF && cmake --build build/fuzz --target bvh_fuzzer
#   build/fuzz/tests/fuzz/bvh_fuzzer -max_total_time=600 CORPUS_DIR tests/data/bad tests/data/good
add_executable(bvh_fuzzer bvh_fuzzer.cpp)
target_link_libraries(bvh_fuzzer PRIVATE ks_motion)
target_link_options(bvh_fuzzer PRIVATE -fsanitize=fuzzer)
