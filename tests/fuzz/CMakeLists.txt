# libFuzzer target for the BVH parser. A project of its own because it needs clang:
#   CC=clang CXX=clang++ cmake -S tests/fuzz -B build/fuzz -G Ninja && cmake --build build/fuzz
#   build/fuzz/bvh_fuzzer -max_total_time=600 CORPUS_DIR tests/data/bad tests/data/good
cmake_minimum_required(VERSION 3.25)
project(KinesphereFuzz LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "the fuzzer needs clang (CXX=clang++)")
endif()
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json REQUIRED)
get_filename_component(KS_ROOT "${CMAKE_CURRENT_SOURCE_DIR}/../.." ABSOLUTE)
add_executable(bvh_fuzzer
  bvh_fuzzer.cpp
  ${KS_ROOT}/core/motion/bvh_reader.cpp
  ${KS_ROOT}/core/motion/bvh_writer.cpp
  ${KS_ROOT}/core/motion/skeleton.cpp
  ${KS_ROOT}/core/motion/clip.cpp
  ${KS_ROOT}/core/motion/euler.cpp
  ${KS_ROOT}/core/motion/forward_kinematics.cpp
  ${KS_ROOT}/core/motion/joint_map.cpp
  ${KS_ROOT}/core/motion/unit_scale.cpp
  ${KS_ROOT}/core/motion/resample.cpp
  ${KS_ROOT}/core/base/read_file.cpp
  ${KS_ROOT}/core/base/huge_pages.cpp
  ${KS_ROOT}/core/base/atomic_file.cpp)
target_include_directories(bvh_fuzzer PRIVATE ${KS_ROOT})
target_link_libraries(bvh_fuzzer PRIVATE Eigen3::Eigen nlohmann_json::nlohmann_json)
target_compile_options(bvh_fuzzer PRIVATE -g -O1 -fsanitize=fuzzer,address,undefined
                                          -fno-sanitize-recover=undefined -Wall -Wextra)
target_link_options(bvh_fuzzer PRIVATE -fsanitize=fuzzer,address,undefined)
