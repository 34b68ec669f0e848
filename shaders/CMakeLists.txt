# kinesphere_shaders: the GLSL sources beside this file, embedded into the binary at build time
# as C++ raw strings, so the program never looks for shader files at run time. Each file
# name.stage becomes ks::shaders::name_stage in the generated "shaders/shader_sources.h".
file(GLOB KS_SHADER_FILES CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/*.vert ${CMAKE_CURRENT_SOURCE_DIR}/*.frag)

set(KS_SHADER_HEADER ${CMAKE_CURRENT_BINARY_DIR}/include/shaders/shader_sources.h)
set(KS_SHADER_SOURCE ${CMAKE_CURRENT_BINARY_DIR}/shader_sources.cpp)
# A CMake list would be split into separate arguments on the command line; pass it joined.
string(REPLACE ";" "|" KS_SHADER_LIST "${KS_SHADER_FILES}")

add_custom_command(
  OUTPUT ${KS_SHADER_HEADER} ${KS_SHADER_SOURCE}
  COMMAND ${CMAKE_COMMAND} -DKS_SHADERS=${KS_SHADER_LIST} -DKS_HEADER=${KS_SHADER_HEADER}
          -DKS_SOURCE=${KS_SHADER_SOURCE} -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_shaders.cmake
  DEPENDS ${KS_SHADER_FILES} ${CMAKE_CURRENT_SOURCE_DIR}/embed_shaders.cmake
  COMMENT "Embedding GLSL shaders"
  VERBATIM)

add_library(kinesphere_shaders STATIC ${KS_SHADER_SOURCE} ${KS_SHADER_HEADER})
target_include_directories(kinesphere_shaders PUBLIC ${CMAKE_CURRENT_BINARY_DIR}/include)
target_link_libraries(kinesphere_shaders PRIVATE ks_flags)
