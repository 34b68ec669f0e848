# kinesphere_core: everything that is not drawing or UI. No GL, GLFW or ImGui here.
# Sources are listed by folder so that a new module is picked up by a re-configure.
file(GLOB_RECURSE KS_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(kinesphere_core STATIC ${KS_CORE_SOURCES})
target_include_directories(kinesphere_core PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(kinesphere_core
  PUBLIC ks_flags Eigen3::Eigen nlohmann_json::nlohmann_json Threads::Threads
  PRIVATE PkgConfig::TINYGLTF)
