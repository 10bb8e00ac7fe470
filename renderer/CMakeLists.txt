# The CPU renderer: camera, tube projection, casters, display pass. No GL; depends on model/ only.
add_library(tubecast_renderer STATIC
  camera.cpp
  camera_json.cpp
  tile_pool.cpp
  frame.cpp
  round_cone.cpp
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
  display.cpp)
target_link_libraries(tubecast_renderer PUBLIC tubecast_model Threads::Threads PRIVATE nlohmann_json::nlohmann_json tubecast_warnings)
