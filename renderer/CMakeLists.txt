# The CPU renderer: camera, casters, display pass. No GL; depends on model/ only.
add_library(tubecast_renderer STATIC camera.cpp tile_pool.cpp block_mip.cpp display.cpp)
target_link_libraries(tubecast_renderer PUBLIC tubecast_model Threads::Threads PRIVATE tubecast_warnings)
