# The CPU renderer: camera, tube projection, sampling, casts, rendering modes, display pass.
# No GL; depends on model/ only. The sub-folders follow a frame (docs/architecture.md).
add_library(tubecast_renderer STATIC
  camera.cpp
  camera_json.cpp
  tile_pool.cpp
  frame.cpp
  projection/round_cone.cpp
  projection/round_cone_x4.cpp
  projection/piece_merge_x4.cpp
  projection/screen_primitive.cpp
  projection/tube_simplify.cpp
  projection/footprint.cpp
  projection/coarse_to_fine.cpp
  sampling/volume_sampler.cpp
  cast/mip_run_x8.cpp
  cast/selective_mip.cpp
  cast/min_max_bricks.cpp
  cast/block_mip.cpp
  cast/composite_cast.cpp
  modes/classification.cpp
  modes/render_mode.cpp
  reference_renderer.cpp
  frame_renderer.cpp
  view_defaults.cpp
  frame_compare.cpp
  display.cpp
  glyphs.cpp
  annotations.cpp
  reformat/vessel_path.cpp
  reformat/reformat_layout.cpp
  reformat/reformat_render.cpp
  reformat/reformat_picture.cpp
  reformat/lumen_profile.cpp
  reformat/wall_profile.cpp
  lines/line_colour.cpp
  lines/segment_tile.cpp
  lines/line_raster.cpp
  lines/line_frame.cpp)
target_link_libraries(tubecast_renderer PUBLIC tubecast_model Threads::Threads PRIVATE nlohmann_json::nlohmann_json tubecast_warnings)
