# The two programs. kinesphere-cli never links GL so it runs without a display.
file(GLOB KS_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
add_executable(kinesphere-cli ${KS_CLI_SOURCES})
target_link_libraries(kinesphere-cli PRIVATE kinesphere_core)

if(KS_BUILD_APP)
  file(GLOB KS_DESKTOP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/desktop/*.cpp)
  add_executable(kinesphere ${KS_DESKTOP_SOURCES})
  target_link_libraries(kinesphere PRIVATE kinesphere_ui kinesphere_render kinesphere_core)
endif()
