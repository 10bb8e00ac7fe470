get_filename_component(TUBECAST_SHARED_DATA "${PROJECT_SOURCE_DIR}/../shared/data" ABSOLUTE)
add_executable(tubecast main.cpp info_command.cpp phantom_command.cpp render_command.cpp bench_command.cpp bench_config.cpp extract_command.cpp reformat_command.cpp measure_command.cpp plaque_tf_command.cpp path_options.cpp bench_plots.cpp bench_scaling.cpp bench_reformat.cpp bench_flow.cpp view_command.cpp
  bench_scenes.cpp scene_setup.cpp flow_options.cpp system_info.cpp mode_options.cpp margin_option.cpp image_size.cpp)
target_compile_definitions(tubecast PRIVATE
  TUBECAST_SHARED_DATA="${TUBECAST_SHARED_DATA}"
  TUBECAST_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  TUBECAST_BUILD_TYPE="${CMAKE_BUILD_TYPE}")
target_link_libraries(tubecast PRIVATE $<$<TARGET_EXISTS:tubecast_viewer>:tubecast_viewer> tubecast_ui_core tubecast_gl tubecast_renderer tubecast_model CLI11::CLI11 nlohmann_json::nlohmann_json
  tubecast_warnings)
