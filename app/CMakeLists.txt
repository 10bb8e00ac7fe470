add_executable(tubecast main.cpp info_command.cpp phantom_command.cpp render_command.cpp scene_setup.cpp image_output.cpp)
target_link_libraries(tubecast PRIVATE tubecast_gl tubecast_renderer tubecast_model CLI11::CLI11 PkgConfig::OIIO tubecast_warnings)
