# The core: one static library per module, each linking only the modules before it, in the order
# that core/LAYERS.md declares (tests/layers checks every #include against it). No GL, GLFW or
# ImGui here. A module's sources are its folder's .cpp files, picked up at configure time.
function(ks_core_module name)
  cmake_parse_arguments(MODULE "" "" "PUBLIC;PRIVATE" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${name}/*.cpp)
  add_library(ks_${name} STATIC ${sources})
  target_link_libraries(ks_${name} PUBLIC ${MODULE_PUBLIC} PRIVATE ${MODULE_PRIVATE})
endfunction()

ks_core_module(base PUBLIC ks_flags)
target_include_directories(ks_base PUBLIC ${CMAKE_SOURCE_DIR})
ks_core_module(jobs PUBLIC ks_base Threads::Threads)
ks_core_module(motion PUBLIC ks_base Eigen3::Eigen PRIVATE nlohmann_json::nlohmann_json)
# Beside motion on its layer: decoding and beats need only base; libsndfile and aubio stay inside.
ks_core_module(audio PUBLIC ks_base PRIVATE PkgConfig::SNDFILE PkgConfig::AUBIO)
ks_core_module(analysis PUBLIC ks_motion ks_jobs)
ks_core_module(graph PUBLIC ks_analysis)
ks_core_module(synthesis PUBLIC ks_graph)
ks_core_module(eval PUBLIC ks_synthesis)
# transition_json.h writes JSON values for the front ends: nlohmann is part of the interface.
ks_core_module(io PUBLIC ks_synthesis nlohmann_json::nlohmann_json PRIVATE PkgConfig::TINYGLTF)
ks_core_module(workflow PUBLIC ks_io ks_eval ks_audio)

# The whole core, for the programs and the end-to-end tests.
add_library(kinesphere_core INTERFACE)
target_link_libraries(kinesphere_core INTERFACE ks_workflow)
