# End to end: the real program renders under Xvfb and a checker reads the PNG. Release only:
# under LeakSanitizer, Mesa's llvmpipe driver is unloaded before the report and leaves ~100
# bytes of its own allocations as "<unknown module>" leaks that no suppression can name, and a
# sanitized desktop program would double the build of the sanitizer suite. The desktop logic
# it drives is in the sanitizer suite through tests/app/desktop.
if(KS_SANITIZE)
  return()
endif()
# A program that runs the kinesphere program under Xvfb, as the CTest test NAME (its program
# NAME_test, from the sources given), under the resource lock every drawing test shares:
# xvfb-run's servers race for display numbers, and one drawing program at a time keeps the two
# cores for it. Exit code 77: Xvfb (or xdotool) is not installed, and the test says so.
function(ks_gl_test name timeout)
  add_executable(${name}_test ${ARGN})
  target_link_libraries(${name}_test PRIVATE kinesphere_ui doctest::doctest ks_flags)
  target_include_directories(${name}_test PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(${name}_test PRIVATE
    KS_DESKTOP_APP="$<TARGET_FILE:kinesphere>"
    KS_CLI="$<TARGET_FILE:kinesphere-cli>"
    KS_APP_TEST_DIR="${CMAKE_CURRENT_BINARY_DIR}"
    KS_BAD_BVH="${PROJECT_SOURCE_DIR}/tests/data/bad"
    ${KS_TEST_PATHS})
  add_dependencies(${name}_test kinesphere kinesphere-cli)
  add_test(NAME ${name} COMMAND ${name}_test)
  set_tests_properties(${name} PROPERTIES
    RESOURCE_LOCK xvfb SKIP_RETURN_CODE 77 TIMEOUT ${timeout})
endfunction()

# Screenshots of the program, read back by a checker.
ks_gl_test(desktop_screenshot 300 desktop_screenshot_test.cpp)
# Real X input: the program on its own Xvfb server, driven by xdotool (tests/app/x_session.h).
# Nine sessions of the program: 300 s leaves room for a loaded machine (120 s ran out at a load
# average of 20).
ks_gl_test(desktop_input 300 desktop_input_test.cpp desktop_layout_input_test.cpp
  desktop_export_input_test.cpp desktop_heatmap_input_test.cpp x_session.cpp)
# Two dancers compared, side by side and in the blind A/B study, with real X input.
ks_gl_test(desktop_compare_input 180 desktop_compare_input_test.cpp x_session.cpp)
# The dance played to a recorded track with no audio device (the silent clock).
ks_gl_test(desktop_music 300 desktop_music_test.cpp)
