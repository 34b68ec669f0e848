# The two programs. kinesphere-cli never links GL so it runs without a display.
file(GLOB KS_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
add_executable(kinesphere-cli ${KS_CLI_SOURCES})
target_link_libraries(kinesphere-cli PRIVATE kinesphere_core)

if(KS_BUILD_APP)
  # The desktop program's logic that needs no window: tested by tests/app/desktop.
  set(KS_DESKTOP_LOGIC analysis_cache_location analysis_job analysis_view clip_library
                       dance_composer desktop_options evaluation_job project_session
                       recent_projects)
  list(TRANSFORM KS_DESKTOP_LOGIC PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/desktop/)
  list(TRANSFORM KS_DESKTOP_LOGIC APPEND .cpp)
  add_library(ks_desktop_logic STATIC ${KS_DESKTOP_LOGIC})
  target_link_libraries(ks_desktop_logic PUBLIC kinesphere_ui kinesphere_core)

  file(GLOB KS_DESKTOP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/desktop/*.cpp)
  list(REMOVE_ITEM KS_DESKTOP_SOURCES ${KS_DESKTOP_LOGIC})
  add_executable(kinesphere ${KS_DESKTOP_SOURCES})
  target_link_libraries(kinesphere PRIVATE ks_desktop_logic kinesphere_render)
endif()

if(KS_BUILD_APP AND KS_SANITIZE)
  # The sanitizer suite checks the desktop logic through its tests, not the program itself
  # (see tests/app/CMakeLists.txt).
  set_target_properties(kinesphere PROPERTIES EXCLUDE_FROM_ALL ON)
endif()
