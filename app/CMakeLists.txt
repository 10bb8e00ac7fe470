add_executable(tubecast main.cpp info_command.cpp phantom_command.cpp render_command.cpp)
target_link_libraries(tubecast PRIVATE tubecast_model CLI11::CLI11 tubecast_warnings)
