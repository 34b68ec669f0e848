# Desktop app tests. Unit tests of the UI logic that needs no window:
foreach(test_name transport_test panel_layout_test orbit_camera_test stage_timer_test
                  timeline_geometry_test segment_colours_test timeline_keys_test
                  transition_alternatives_test heatmap_geometry_test file_listing_test
                  joint_map_fixit_test)
  add_executable(${test_name} ${test_name}.cpp)
  target_link_libraries(${test_name} PRIVATE ks_test_main kinesphere_ui)
  doctest_discover_tests(${test_name} TEST_PREFIX "${test_name}: ")
endforeach()

# ...and of the program's own logic that needs no window (ks_desktop_logic, app/CMakeLists.txt:
# the command line, the background jobs and the controllers).
foreach(test_name desktop_options_test analysis_cache_location_test analysis_job_test
                  dance_composer_test project_session_test evaluation_job_test
                  background_run_test telemetry_test library_controller_test
                  dance_controller_test heatmap_controller_test evaluation_controller_test
                  joint_fix_controller_test project_controller_test)
  add_executable(${test_name} ${test_name}.cpp)
  target_link_libraries(${test_name} PRIVATE ks_test_main ks_desktop_logic)
  doctest_discover_tests(${test_name} TEST_PREFIX "${test_name}: ")
endforeach()

# End to end: the real program renders under Xvfb and a checker reads the PNG.
# Xvfb servers started by parallel tests race for display numbers, hence the resource lock.
add_executable(desktop_screenshot_test desktop_screenshot_test.cpp)
target_link_libraries(desktop_screenshot_test PRIVATE kinesphere_ui doctest::doctest ks_flags)
target_compile_definitions(desktop_screenshot_test PRIVATE
  KS_DESKTOP_APP="$<TARGET_FILE:kinesphere>"
  KS_CLI="$<TARGET_FILE:kinesphere-cli>"
  KS_APP_TEST_DIR="${CMAKE_CURRENT_BINARY_DIR}"
  KS_CMU_BVH="/usr/share/assimp/models/BVH"
  KS_BAD_BVH="${PROJECT_SOURCE_DIR}/tests/data/bad"
  KS_SHARED_MOCAP="${KS_SHARED_MOCAP}")
add_dependencies(desktop_screenshot_test kinesphere kinesphere-cli)

add_test(NAME desktop_screenshot COMMAND desktop_screenshot_test)
# 77: xvfb-run is not installed, so nothing could be drawn (the test says so).
set_tests_properties(desktop_screenshot PROPERTIES
  RESOURCE_LOCK xvfb SKIP_RETURN_CODE 77 TIMEOUT 300)
if(KS_SANITIZE)
  # Mesa's llvmpipe driver is unloaded before LeakSanitizer reports, leaving ~100 bytes of its
  # own allocations as "<unknown module>" leaks that no suppression can name. The app's own
  # logic is leak-checked by the unit tests above; this end-to-end test checks the rest.
  set_tests_properties(desktop_screenshot PROPERTIES ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1")
endif()
