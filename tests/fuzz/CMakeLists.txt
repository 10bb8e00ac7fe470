# Fuzz targets for every parser the project owns. Each target is built one of two ways:
#   fuzz_<name>         libFuzzer (clang, -DTUBECAST_FUZZ=ON), run by scripts/fuzz;
#   fuzz_replay_<name>  the same entry point over its corpus (seeds and every input that once
#                       failed), run by ctest with any compiler.
set(TUBECAST_FUZZ_TARGETS tre vtp swc vtk_legacy metaimage camera_json transfer_function)
foreach(name IN LISTS TUBECAST_FUZZ_TARGETS)
  set(libs tubecast_model)
  if(name STREQUAL "camera_json")
    list(APPEND libs tubecast_renderer)
  endif()
  if(TUBECAST_FUZZ)
    add_executable(fuzz_${name} ${name}_fuzz.cpp)
    target_link_libraries(fuzz_${name} PRIVATE ${libs} tubecast_warnings)
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  else()
    add_executable(fuzz_replay_${name} ${name}_fuzz.cpp replay_main.cpp)
    target_link_libraries(fuzz_replay_${name} PRIVATE ${libs} tubecast_warnings)
    add_test(NAME Fuzz.Replay.${name}
      COMMAND fuzz_replay_${name} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
  endif()
endforeach()
