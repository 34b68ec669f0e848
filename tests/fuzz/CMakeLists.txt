# libFuzzer targets, one for each file the product reads (scripts/fuzz.sh runs them all from
# tests/data/seeds and tests/data/bad). They need clang, so they build in a configuration of
# their own:
#   CC=clang CXX=clang++ cmake -S . -B build/fuzz -G Ninja -DKS_FUZZ=ON -DKS_BUILD_APP=OFF \
#     -DKS_BUILD_TESTS=OFF && cmake --build build/fuzz --target ks_fuzzers
#   build/fuzz/tests/fuzz/bvh_fuzzer -max_total_time=600 CORPUS_DIR tests/data/seeds/bvh

# ks_fuzzer(NAME LIBRARY...): the fuzzer NAME from NAME.cpp.
add_custom_target(ks_fuzzers)
function(ks_fuzzer name)
  add_executable(${name} ${name}.cpp)
  target_include_directories(${name} PRIVATE ${CMAKE_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE ${ARGN})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  add_dependencies(ks_fuzzers ${name})
endfunction()

ks_fuzzer(bvh_fuzzer ks_motion)
ks_fuzzer(project_fuzzer ks_io)
ks_fuzzer(analysis_cache_fuzzer ks_io)
ks_fuzzer(plan_fuzzer ks_io)
ks_fuzzer(joint_map_fuzzer ks_motion)
ks_fuzzer(label_rule_fuzzer ks_eval)
ks_fuzzer(label_csv_fuzzer ks_eval)
ks_fuzzer(label_distances_fuzzer ks_eval)
ks_fuzzer(audio_fuzzer ks_audio)

# The seeds no CLI command writes (plans, audio): see scripts/make_fuzz_seeds.sh.
add_executable(write_seeds write_seeds.cpp)
target_link_libraries(write_seeds PRIVATE ks_io ks_audio)
