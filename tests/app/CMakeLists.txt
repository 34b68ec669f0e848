# End to end: the real program renders under Xvfb and a checker reads the PNG. Release only:
# under LeakSanitizer, Mesa's llvmpipe driver is unloaded before the report and leaves ~100
# bytes of its own allocations as "<unknown module>" leaks that no suppression can name, and a
# sanitized desktop program would double the build of the sanitizer suite. The desktop logic
# it drives is in the sanitizer suite through tests/app/desktop.
if(KS_SANITIZE)
  return()
endif()
# Xvfb servers started by parallel tests race for display numbers, hence the resource lock.
add_executable(desktop_screenshot_test desktop_screenshot_test.cpp)
target_link_libraries(desktop_screenshot_test PRIVATE kinesphere_ui doctest::doctest ks_flags)
target_compile_definitions(desktop_screenshot_test PRIVATE
  KS_DESKTOP_APP="$<TARGET_FILE:kinesphere>"
  KS_CLI="$<TARGET_FILE:kinesphere-cli>"
  KS_APP_TEST_DIR="${CMAKE_CURRENT_BINARY_DIR}"
  KS_BAD_BVH="${PROJECT_SOURCE_DIR}/tests/data/bad"
  ${KS_TEST_PATHS})
add_dependencies(desktop_screenshot_test kinesphere kinesphere-cli)

add_test(NAME desktop_screenshot COMMAND desktop_screenshot_test)
# 77: xvfb-run is not installed, so nothing could be drawn (the test says so).
set_tests_properties(desktop_screenshot PROPERTIES
  RESOURCE_LOCK xvfb SKIP_RETURN_CODE 77 TIMEOUT 300)

# Real X input: the program on its own Xvfb server, driven by xdotool (tests/app/x_session.h).
add_executable(desktop_input_test desktop_input_test.cpp desktop_layout_input_test.cpp
  desktop_export_input_test.cpp desktop_heatmap_input_test.cpp x_session.cpp)
target_link_libraries(desktop_input_test PRIVATE kinesphere_core doctest::doctest ks_flags)
target_include_directories(desktop_input_test PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(desktop_input_test PRIVATE
  KS_DESKTOP_APP="$<TARGET_FILE:kinesphere>"
  KS_CLI="$<TARGET_FILE:kinesphere-cli>"
  KS_APP_TEST_DIR="${CMAKE_CURRENT_BINARY_DIR}"
  ${KS_TEST_PATHS})
add_dependencies(desktop_input_test kinesphere)
add_test(NAME desktop_input COMMAND desktop_input_test)
# 77: Xvfb or xdotool is not installed (the test says so). Nine sessions of the program: 300 s
# leaves room for a loaded machine (120 s ran out at a load average of 20).
set_tests_properties(desktop_input PROPERTIES
  RESOURCE_LOCK xvfb SKIP_RETURN_CODE 77 TIMEOUT 300)

# Two dancers compared, side by side and in the blind A/B study, with real X input.
add_executable(desktop_compare_input_test desktop_compare_input_test.cpp x_session.cpp)
target_link_libraries(desktop_compare_input_test PRIVATE kinesphere_ui doctest::doctest ks_flags)
target_include_directories(desktop_compare_input_test PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(desktop_compare_input_test PRIVATE
  KS_DESKTOP_APP="$<TARGET_FILE:kinesphere>"
  KS_CLI="$<TARGET_FILE:kinesphere-cli>"
  KS_APP_TEST_DIR="${CMAKE_CURRENT_BINARY_DIR}"
  ${KS_TEST_PATHS})
add_dependencies(desktop_compare_input_test kinesphere)
add_test(NAME desktop_compare_input COMMAND desktop_compare_input_test)
# 77: Xvfb or xdotool is not installed (the test says so).
set_tests_properties(desktop_compare_input PROPERTIES
  RESOURCE_LOCK xvfb SKIP_RETURN_CODE 77 TIMEOUT 180)

# The dance played to a recorded track with no audio device (the silent clock).
add_executable(desktop_music_test desktop_music_test.cpp)
target_link_libraries(desktop_music_test PRIVATE kinesphere_ui doctest::doctest ks_flags)
target_include_directories(desktop_music_test PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(desktop_music_test PRIVATE
  KS_DESKTOP_APP="$<TARGET_FILE:kinesphere>"
  KS_CLI="$<TARGET_FILE:kinesphere-cli>"
  KS_APP_TEST_DIR="${CMAKE_CURRENT_BINARY_DIR}"
  ${KS_TEST_PATHS})
add_dependencies(desktop_music_test kinesphere)
add_test(NAME desktop_music COMMAND desktop_music_test)
set_tests_properties(desktop_music PROPERTIES
  RESOURCE_LOCK xvfb SKIP_RETURN_CODE 77 TIMEOUT 300)
