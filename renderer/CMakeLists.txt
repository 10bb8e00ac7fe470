# The CPU renderer: camera, tube projection, casters, display pass. No GL; depends on model/ only.
# The transfer-function presets of assets/ are built in.
set(PRESETS_HEADER "${CMAKE_CURRENT_BINARY_DIR}/generated/embedded_presets.h")
tubecast_embed_text("${PRESETS_HEADER}"
  "kPresetCta=${PROJECT_SOURCE_DIR}/assets/transfer_functions/cta.json"
  "kPresetTofMra=${PROJECT_SOURCE_DIR}/assets/transfer_functions/tof-mra.json"
  "kPresetBone=${PROJECT_SOURCE_DIR}/assets/transfer_functions/bone.json")

add_library(tubecast_renderer STATIC
  camera.cpp
  camera_json.cpp
  tile_pool.cpp
  frame.cpp
  round_cone.cpp
  round_cone_x4.cpp
  mip_run_x8.cpp
  screen_primitive.cpp
  footprint.cpp
  tube_simplify.cpp
  visibility.cpp
  volume_sampler.cpp
  selective_mip.cpp
  min_max_bricks.cpp
  block_mip.cpp
  reference_renderer.cpp
  frame_renderer.cpp
  view_defaults.cpp
  frame_compare.cpp
  display.cpp
  classification.cpp
  render_mode.cpp
  composite_cast.cpp
  transfer_presets.cpp
  "${PRESETS_HEADER}")
target_include_directories(tubecast_renderer PRIVATE "${CMAKE_CURRENT_BINARY_DIR}/generated")
target_link_libraries(tubecast_renderer PUBLIC tubecast_model Threads::Threads PRIVATE nlohmann_json::nlohmann_json tubecast_warnings)
