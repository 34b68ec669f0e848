# The two programs. kinesphere-cli never links GL so it runs without a display.
file(GLOB KS_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
add_executable(kinesphere-cli ${KS_CLI_SOURCES})
target_link_libraries(kinesphere-cli PRIVATE kinesphere_core)

if(KS_BUILD_APP)
  # The desktop program's logic that needs no window: the command line, the background jobs,
  # one controller per concern (library and analysis, dance and timeline, similarity map,
  # evaluation, joint fixing, project and files, telemetry). tests/app/desktop tests it; the
  # program links it.
  set(KS_DESKTOP_LOGIC_SOURCES
      analysed_clips.cpp analysis_cache_location.cpp analysis_job.cpp analysis_view.cpp clip_library.cpp
      audio_clock.cpp composer_guide.cpp dance_composer.cpp dance_controller.cpp dance_plan.cpp dance_recompose.cpp dance_recipes.cpp desktop_options.cpp
      evaluation_controller.cpp
      evaluation_job.cpp figure_placement.cpp file_paths.cpp heatmap_controller.cpp heatmap_job.cpp joint_fix_controller.cpp
      library_controller.cpp music_playback.cpp music_player.cpp project_controller.cpp project_menu.cpp project_session.cpp
      recent_projects.cpp recompose.cpp session_dump.cpp soak_run.cpp state_report.cpp telemetry.cpp
      compare_session.cpp ab_study_controller.cpp)
  list(TRANSFORM KS_DESKTOP_LOGIC_SOURCES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/desktop/)
  add_library(ks_desktop_logic STATIC ${KS_DESKTOP_LOGIC_SOURCES})
  target_link_libraries(ks_desktop_logic PUBLIC kinesphere_ui kinesphere_core
                        PRIVATE PkgConfig::PORTAUDIO PkgConfig::ALSA PkgConfig::JACK)

  # The window, the viewport and the wiring of the controllers to the panels.
  file(GLOB KS_DESKTOP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/desktop/*.cpp)
  list(REMOVE_ITEM KS_DESKTOP_SOURCES ${KS_DESKTOP_LOGIC_SOURCES})
  add_executable(kinesphere ${KS_DESKTOP_SOURCES})
  target_link_libraries(kinesphere PRIVATE ks_desktop_logic kinesphere_render)
  if(KS_SANITIZE)
    # The sanitizer suite checks the desktop logic through its tests, not the program itself
    # (see tests/app/CMakeLists.txt).
    set_target_properties(kinesphere PROPERTIES EXCLUDE_FROM_ALL ON)
  endif()
endif()
