find_package(GTest REQUIRED)
include(GoogleTest)

# Tests read real data from ../shared/data beside the repository (never copied in).
get_filename_component(TUBECAST_SHARED_DATA "${PROJECT_SOURCE_DIR}/../shared/data" ABSOLUTE)

add_executable(tubecast_tests
  volume_test.cpp
  vessel_tree_test.cpp
  real_data_test.cpp
  round_trip_test.cpp
  phantom_test.cpp
  malformed_input_test.cpp
  vtp_encoding_test.cpp
  tre_reader_test.cpp
  round_cone_test.cpp
  footprint_test.cpp
  selective_mip_test.cpp
  hard_cases_test.cpp
  display_test.cpp
  camera_test.cpp
  golden_test.cpp
  rendering_modes_test.cpp
  render_command_test.cpp
  renderer_stress_test.cpp
  render_worker_test.cpp
  resource_limits_test.cpp
  transfer_function_test.cpp)
target_link_libraries(tubecast_tests PRIVATE tubecast_ui_core tubecast_gl tubecast_renderer tubecast_model PkgConfig::OIIO GTest::gtest_main ${ITK_LIBRARIES} tubecast_warnings)
target_include_directories(tubecast_tests SYSTEM PRIVATE ${ITK_INCLUDE_DIRS})
target_compile_definitions(tubecast_tests PRIVATE
  TUBECAST_SHARED_DATA="${TUBECAST_SHARED_DATA}"
  TUBECAST_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  TUBECAST_BINARY="$<TARGET_FILE:tubecast>")
add_dependencies(tubecast_tests tubecast)
gtest_discover_tests(tubecast_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)

# The window under Xvfb, driven by xdotool (needs the window build).
if(TARGET tubecast_viewer)
  find_program(XVFB_RUN xvfb-run REQUIRED)
  add_executable(tubecast_viewer_tests viewer_test.cpp)
  target_link_libraries(tubecast_viewer_tests PRIVATE PkgConfig::OIIO ZLIB::ZLIB GTest::gtest_main tubecast_warnings)
  target_compile_definitions(tubecast_viewer_tests PRIVATE
    TUBECAST_SHARED_DATA="${TUBECAST_SHARED_DATA}"
    TUBECAST_BINARY="$<TARGET_FILE:tubecast>")
  add_dependencies(tubecast_viewer_tests tubecast)
  foreach(name DrivenByXdotool KeepsGoingThroughFaults RenderingModes)
    add_test(NAME Viewer.${name}
      COMMAND ${XVFB_RUN} -a -s "-screen 0 1280x1024x24" $<TARGET_FILE:tubecast_viewer_tests> --gtest_filter=Viewer.${name})
    set_tests_properties(Viewer.${name} PROPERTIES TIMEOUT 300)
  endforeach()
endif()

# Every fuzz target replayed over its corpus.
add_subdirectory(fuzz)

# Kernel microbenchmarks (built with the tests so they keep compiling; not run by ctest).
find_package(benchmark REQUIRED)
add_executable(tubecast_kernels benchmarks/kernels_benchmark.cpp)
target_link_libraries(tubecast_kernels PRIVATE tubecast_renderer tubecast_model benchmark::benchmark tubecast_warnings)
