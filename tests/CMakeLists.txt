# Tests, mirroring the source tree: one doctest executable per module (tests/core/<module>,
# tests/render, tests/ui, tests/app/desktop, tests/app/cli), whose test cases CTest runs one by
# one in parallel. A module's tests link that module and those before it, so code that calls
# upward fails to link here. tests/layers checks every #include against core/LAYERS.md.
find_package(doctest REQUIRED)
include(${doctest_DIR}/doctest.cmake)

get_filename_component(KS_SHARED_MOCAP "${CMAKE_SOURCE_DIR}/../shared/mocap" ABSOLUTE)
# Where the tests find their data (tests/test_support.h reads these); tests/app uses them too.
set(KS_TEST_PATHS
  KS_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  KS_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
  KS_SHARED_MOCAP="${KS_SHARED_MOCAP}"
  KS_CMU_BVH="/usr/share/assimp/models/BVH"
  KS_MUSIC_TRACK="/usr/share/games/gunroar/sounds/musics/gr1.ogg")
add_library(ks_test_main STATIC test_main.cpp)
target_link_libraries(ks_test_main PUBLIC ks_base doctest::doctest)
target_compile_definitions(ks_test_main PUBLIC ${KS_TEST_PATHS}
  KS_CLI="$<TARGET_FILE:kinesphere-cli>")

if(KS_TSAN)
  # The ThreadSanitizer suite (scripts/test.sh, docs/RELIABILITY.md): the tests of the code that
  # runs threads, in one program so that only it and the core are built: the thread pool, the
  # library analysis and style library (tiles on the pool), the graph rebuild, and the desktop
  # program's background jobs (their shared BackgroundRun, and the analysis job).
  set(tsan_sources core/jobs/thread_pool_test.cpp core/jobs/progress_test.cpp
      core/analysis/library_analysis_test.cpp core/analysis/style_library_test.cpp
      core/analysis/posture_tiles_test.cpp core/analysis/posture_budget_test.cpp
      core/graph/motion_graph_test.cpp
      app/desktop/background_run_test.cpp)
  list(TRANSFORM tsan_sources PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/)
  add_executable(tsan_tests ${tsan_sources})
  target_link_libraries(tsan_tests PRIVATE ks_test_main kinesphere_core)
  doctest_discover_tests(tsan_tests TEST_PREFIX "tsan: ")
  return()
endif()

# ks_test_suite(NAME FOLDER LIBRARY...): the executable NAME_tests of FOLDER's *_test.cpp files.
function(ks_test_suite name folder)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*_test.cpp)
  add_executable(${name}_tests ${sources})
  target_link_libraries(${name}_tests PRIVATE ks_test_main ${ARGN})
  doctest_discover_tests(${name}_tests TEST_PREFIX "${name}: ")
endfunction()

ks_test_suite(base core/base ks_base)
ks_test_suite(jobs core/jobs ks_jobs)
ks_test_suite(motion core/motion ks_motion)
# The audio tests also write files of their own with libsndfile (a stereo one, for instance).
ks_test_suite(audio core/audio ks_audio PkgConfig::SNDFILE)
# The heatmap's tests also mark its candidates with a built graph (core/graph/heatmap_kept).
ks_test_suite(analysis core/analysis ks_analysis ks_graph)
ks_test_suite(graph core/graph ks_graph)
ks_test_suite(synthesis core/synthesis ks_synthesis)
ks_test_suite(eval core/eval ks_eval)
ks_test_suite(io core/io ks_io)
ks_test_suite(workflow core/workflow ks_workflow)
# End to end through the real kinesphere-cli (some tests read its outputs back with the core).
ks_test_suite(cli app/cli kinesphere_core)
add_dependencies(cli_tests kinesphere-cli)

# The fuzz targets of tests/fuzz, compiled without libFuzzer, over every seed and regression file.
file(GLOB fuzz_targets CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/*_fuzzer.cpp)
add_executable(fuzz_regressions_tests fuzz/fuzz_regressions_test.cpp ${fuzz_targets})
target_compile_definitions(fuzz_regressions_tests PRIVATE KS_FUZZ_TARGET_ONLY)
target_link_libraries(fuzz_regressions_tests PRIVATE ks_test_main kinesphere_core)
doctest_discover_tests(fuzz_regressions_tests TEST_PREFIX "fuzz: ")

# The source checks: includes against the layers, file and function sizes, test names.
foreach(check check_layers check_sizes check_test_names)
  add_test(NAME ${check} COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/layers/${check}.py
                                 ${CMAKE_SOURCE_DIR})
  add_test(NAME ${check}_self_test
           COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/layers/${check}_test.py)
endforeach()

# The dispatched kernels' objects define only symbols of their own instruction set.
add_test(NAME check_isa_symbols
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/layers/check_isa_symbols.py
                 "$<TARGET_OBJECTS:ks_analysis>" "$<TARGET_OBJECTS:ks_graph>"
         COMMAND_EXPAND_LISTS)
add_test(NAME check_isa_symbols_self_test
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/layers/check_isa_symbols_test.py)

if(KS_BUILD_APP)
  ks_test_suite(render render kinesphere_render)
  ks_test_suite(ui ui kinesphere_ui)
  # The framing of previews is checked with the program's camera (render/camera, no GL call).
  ks_test_suite(desktop app/desktop ks_desktop_logic kinesphere_render)
  add_subdirectory(app)
endif()
