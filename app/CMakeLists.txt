add_executable(tubecast main.cpp info_command.cpp phantom_command.cpp render_command.cpp)
target_link_libraries(tubecast PRIVATE tubecast_renderer tubecast_model CLI11::CLI11 nlohmann_json::nlohmann_json PkgConfig::OIIO tubecast_warnings)
