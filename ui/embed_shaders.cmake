# Writes OUTPUT, a header holding each shader file as a raw string literal.
file(WRITE "${OUTPUT}" "// Generated from shaders/ by ui/embed_shaders.cmake; do not edit.\n#pragma once\n\n")
# SHADERS is "name=path|name=path" (a CMake list would split the command line).
string(REPLACE "|" ";" SHADERS "${SHADERS}")
foreach(pair IN LISTS SHADERS)
  string(REPLACE "=" ";" parts "${pair}")
  list(GET parts 0 name)
  list(GET parts 1 path)
  file(READ "${path}" text)
  file(APPEND "${OUTPUT}" "inline constexpr const char* ${name} = R\"glsl(${text})glsl\";\n\n")
endforeach()
