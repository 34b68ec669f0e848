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
# The dispatched kernels (core/base/cpu_isa.h): each instruction set's translation unit gets its
# own -march, after any KS_NATIVE one, and stays out of unity batches so its flags reach no other
# code. No multiply-add contraction: outside Eigen's GEMMs every level rounds as the baseline
# does. GCC 12's AVX-512 intrinsic headers, inlined through Eigen, trip -Wmaybe-uninitialized.
function(ks_isa_sources)
  foreach(source ${ARGN})
    get_filename_component(stem ${source} NAME_WE)
    if(stem MATCHES "_baseline$")
      set(flags -march=x86-64 -mtune=generic)
    elseif(stem MATCHES "_avx2$")
      set(flags -march=x86-64-v3 -mtune=generic)
    elseif(stem MATCHES "_avx512$")
      set(flags -march=x86-64-v4 -mtune=generic -mprefer-vector-width=512
                $<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>)
    else()
      message(FATAL_ERROR "ks_isa_sources: ${source} names no instruction set")
    endif()
    list(APPEND flags -ffp-contract=off)
    set_source_files_properties(${source} PROPERTIES COMPILE_OPTIONS "${flags}"
                                SKIP_UNITY_BUILD_INCLUSION ON)
  endforeach()
endfunction()
ks_isa_sources(analysis/posture_kernels_baseline.cpp analysis/posture_kernels_avx2.cpp
               analysis/posture_kernels_avx512.cpp graph/graph_kernels_baseline.cpp
               graph/graph_kernels_avx2.cpp graph/graph_kernels_avx512.cpp)
ks_core_module(graph PUBLIC ks_analysis)
ks_core_module(synthesis PUBLIC ks_graph)
ks_core_module(eval PUBLIC ks_synthesis)
# transition_json.h writes JSON values for the front ends: nlohmann is part of the interface.
ks_core_module(io PUBLIC ks_synthesis nlohmann_json::nlohmann_json PRIVATE PkgConfig::TINYGLTF)
ks_core_module(workflow PUBLIC ks_io ks_eval ks_audio)

# The whole core, for the programs and the end-to-end tests.
add_library(kinesphere_core INTERFACE)
target_link_libraries(kinesphere_core INTERFACE ks_workflow)
