# Tests: doctest files mirroring core/ (tests/core/<module>/<name>_test.cpp), CLI end-to-end
# tests (tests/cli/*_test.cpp) and the bad-input corpus (tests/data). Each test file is its own
# executable, so CTest runs them in parallel and one module's tests build without the others.
find_package(doctest REQUIRED)
include(${doctest_DIR}/doctest.cmake)

get_filename_component(KS_SHARED_MOCAP "${CMAKE_SOURCE_DIR}/../shared/mocap" ABSOLUTE)
add_library(ks_test_main STATIC test_main.cpp)
target_link_libraries(ks_test_main PUBLIC kinesphere_core doctest::doctest)
target_compile_definitions(ks_test_main PUBLIC
  KS_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  KS_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
  KS_SHARED_MOCAP="${KS_SHARED_MOCAP}"
  KS_CMU_BVH="/usr/share/assimp/models/BVH"
  KS_CLI="$<TARGET_FILE:kinesphere-cli>")

file(GLOB_RECURSE KS_TEST_FILES CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/core/*_test.cpp ${CMAKE_CURRENT_SOURCE_DIR}/cli/*_test.cpp)
foreach(test_file ${KS_TEST_FILES})
  get_filename_component(test_name ${test_file} NAME_WE)
  add_executable(${test_name} ${test_file})
  target_link_libraries(${test_name} PRIVATE ks_test_main)
  if(test_file MATCHES "/cli/")
    add_dependencies(${test_name} kinesphere-cli)
  endif()
  doctest_discover_tests(${test_name} TEST_PREFIX "${test_name}: ")
endforeach()

if(KS_BUILD_APP)
  add_subdirectory(app)
endif()
