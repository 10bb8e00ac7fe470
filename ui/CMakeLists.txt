# GL side of the display: the shaders of shaders/ embedded at build time, a GL function loader,
# the GLSL display pass, and headless contexts (OSMesa, EGL). The window (GLFW + ImGui) joins
# it with TUBECAST_BUILD_UI.
set(EMBEDDED "${CMAKE_CURRENT_BINARY_DIR}/generated/embedded_shaders.h")
tubecast_embed_text("${EMBEDDED}"
  "kDisplayVertexShader=${PROJECT_SOURCE_DIR}/shaders/display.vert"
  "kDisplayFragmentShader=${PROJECT_SOURCE_DIR}/shaders/display.frag")

find_package(OpenGL REQUIRED COMPONENTS EGL)

add_library(tubecast_gl STATIC gl_functions.cpp gl_display.cpp headless_gl.cpp display_pass.cpp "${EMBEDDED}")
target_include_directories(tubecast_gl PRIVATE "${CMAKE_CURRENT_BINARY_DIR}/generated")
target_link_libraries(tubecast_gl PUBLIC tubecast_renderer PRIVATE OpenGL::EGL ${CMAKE_DL_LIBS} tubecast_warnings)

# The rest of ui/ without GL: picking, view state, image files, background loading, the render
# worker thread (testable, and run under ThreadSanitizer, without a window).
add_library(tubecast_ui_core STATIC pick.cpp viewer_state.cpp input_actions.cpp image_output.cpp async_loader.cpp render_worker.cpp extraction_job.cpp vessel_view_state.cpp screenshot_names.cpp session.cpp file_listing.cpp held_key_releases.cpp flow_setup.cpp flow_playback.cpp)
target_link_libraries(tubecast_ui_core PUBLIC tubecast_renderer Threads::Threads PRIVATE ${CMAKE_DL_LIBS} tubecast_warnings)

# OpenImageIO behind a module loaded on the first image write (image_output.h says why). It is
# built beside the executable, where writeImage looks first.
add_library(tubecast_image_io MODULE image_io_module.cpp)
target_link_libraries(tubecast_image_io PRIVATE PkgConfig::OIIO tubecast_warnings)
set_target_properties(tubecast_image_io PROPERTIES PREFIX "lib" CXX_VISIBILITY_PRESET hidden
  LIBRARY_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/app")
target_compile_definitions(tubecast_ui_core PRIVATE TUBECAST_IMAGE_IO_NAME="libtubecast_image_io.so"
  TUBECAST_IMAGE_IO_PATH="${PROJECT_BINARY_DIR}/app/libtubecast_image_io.so")
add_dependencies(tubecast_ui_core tubecast_image_io)

if(TUBECAST_BUILD_UI)
  # The window: GLFW, Dear ImGui (Debian's libimgui-dev; its GLFW and OpenGL 3 backends are
  # compiled from the sources Debian ships as examples).
  pkg_check_modules(GLFW REQUIRED IMPORTED_TARGET glfw3)
  pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
  set(IMGUI_BACKENDS /usr/share/doc/libimgui-dev/examples/backends)
  add_library(imgui_backends STATIC ${IMGUI_BACKENDS}/imgui_impl_glfw.cpp ${IMGUI_BACKENDS}/imgui_impl_opengl3.cpp)
  target_include_directories(imgui_backends SYSTEM PUBLIC /usr/include/imgui/backends)
  target_link_libraries(imgui_backends PUBLIC PkgConfig::IMGUI PkgConfig::GLFW ${CMAKE_DL_LIBS})
  add_library(tubecast_viewer STATIC viewer.cpp viewer_panels.cpp viewer_input.cpp viewer_menus.cpp viewer_extract.cpp viewer_flow.cpp viewer_session.cpp viewer_annotations.cpp viewer_browser.cpp mode_panel.cpp views/vessel_views.cpp views/view_texture.cpp)
  target_compile_definitions(tubecast_viewer PUBLIC TUBECAST_HAVE_VIEWER=1)
  target_link_libraries(tubecast_viewer PUBLIC tubecast_ui_core tubecast_gl PRIVATE imgui_backends tubecast_warnings)
endif()
