# GL side of the display: the shaders of shaders/ embedded at build time, a GL function loader,
# the GLSL display pass, and headless contexts (OSMesa, EGL). The window (GLFW + ImGui) joins
# it with TUBECAST_BUILD_UI.
set(TUBECAST_SHADERS
  "kDisplayVertexShader=${PROJECT_SOURCE_DIR}/shaders/display.vert"
  "kDisplayFragmentShader=${PROJECT_SOURCE_DIR}/shaders/display.frag")
string(REPLACE ";" "|" TUBECAST_SHADERS_ARG "${TUBECAST_SHADERS}")
set(EMBEDDED "${CMAKE_CURRENT_BINARY_DIR}/generated/embedded_shaders.h")
add_custom_command(OUTPUT "${EMBEDDED}"
  COMMAND ${CMAKE_COMMAND} "-DOUTPUT=${EMBEDDED}" "-DSHADERS=${TUBECAST_SHADERS_ARG}" -P "${CMAKE_CURRENT_SOURCE_DIR}/embed_shaders.cmake"
  DEPENDS "${PROJECT_SOURCE_DIR}/shaders/display.vert" "${PROJECT_SOURCE_DIR}/shaders/display.frag" embed_shaders.cmake
  COMMENT "Embedding shaders" VERBATIM)

find_library(OSMESA_LIBRARY OSMesa REQUIRED)
find_package(OpenGL REQUIRED COMPONENTS EGL)

add_library(tubecast_gl STATIC gl_functions.cpp gl_display.cpp headless_gl.cpp display_pass.cpp "${EMBEDDED}")
target_include_directories(tubecast_gl PRIVATE "${CMAKE_CURRENT_BINARY_DIR}/generated")
target_link_libraries(tubecast_gl PUBLIC tubecast_renderer PRIVATE ${OSMESA_LIBRARY} OpenGL::EGL tubecast_warnings)
