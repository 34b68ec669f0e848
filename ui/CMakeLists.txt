# kinesphere_ui: Dear ImGui panels, one file per panel. Turns user intent into calls on core and
# render; never analyses anything itself.
file(GLOB KS_UI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(kinesphere_ui STATIC ${KS_UI_SOURCES})
target_link_libraries(kinesphere_ui
  PUBLIC kinesphere_core kinesphere_render PkgConfig::IMGUI
         # The GLFW and OpenGL 3 backends inside libimgui.a call GLFW.
         PkgConfig::GLFW
  PRIVATE ks_flags)
