# Writes a header and a source that hold every shader file as a C++ raw string.
# Inputs: KS_SHADERS (files joined with '|'), KS_HEADER and KS_SOURCE (output paths).
string(REPLACE "|" ";" shader_files "${KS_SHADERS}")
set(delimiter "ksglsl")

set(header "#pragma once\n// Generated from shaders/ by embed_shaders.cmake; edit the GLSL files, not this.\n\n")
string(APPEND header "namespace ks::shaders {\n\n")
set(source "// Generated from shaders/ by embed_shaders.cmake; edit the GLSL files, not this.\n\n")
string(APPEND source "#include \"shaders/shader_sources.h\"\n\nnamespace ks::shaders {\n\n")

foreach(file ${shader_files})
  get_filename_component(file_name ${file} NAME)
  string(MAKE_C_IDENTIFIER ${file_name} symbol)
  file(READ ${file} text)
  string(FIND "${text}" ")${delimiter}\"" clash)
  if(NOT clash EQUAL -1)
    message(FATAL_ERROR "${file} contains the raw-string delimiter ')${delimiter}\"'")
  endif()
  string(APPEND header "/// The GLSL source of shaders/${file_name}.\nextern const char ${symbol}[];\n")
  string(APPEND source "const char ${symbol}[] = R\"${delimiter}(${text})${delimiter}\";\n\n")
endforeach()

string(APPEND header "\n}  // namespace ks::shaders\n")
string(APPEND source "}  // namespace ks::shaders\n")
file(WRITE ${KS_HEADER} "${header}")
file(WRITE ${KS_SOURCE} "${source}")
