# kinesphere_render: OpenGL objects and drawers. It draws what it is given and decides nothing.
file(GLOB KS_RENDER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(kinesphere_render STATIC ${KS_RENDER_SOURCES})
target_link_libraries(kinesphere_render
  PUBLIC ks_motion glad glm::glm OpenGL::GL
  PRIVATE kinesphere_shaders ks_flags)
