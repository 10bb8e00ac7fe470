find_package(GTest REQUIRED)
include(GoogleTest)

# Tests read real data from ../shared/data beside the repository (never copied in).
get_filename_component(TUBECAST_SHARED_DATA "${PROJECT_SOURCE_DIR}/../shared/data" ABSOLUTE)

# The suite mirrors the rooms: tests/model, tests/renderer, tests/ui, tests/app, one file per
# unit; tests/scenarios holds the cross-cutting suites (goldens, stress, hard cases).
add_executable(tubecast_tests
  model/volume_test.cpp
  model/vessel_tree_test.cpp
  model/real_data_test.cpp
  model/wall_profile_test.cpp
  model/cerebral_tree_test.cpp
  model/space_colonization_test.cpp
  model/round_trip_test.cpp
  model/phantom_test.cpp
  model/vtp_encoding_test.cpp
  model/tre_reader_test.cpp
  model/transfer_function_test.cpp
  model/resource_limits_test.cpp
  model/extraction_test.cpp
  model/brava_extraction_test.cpp
  model/mra_mask_test.cpp
  model/axis_lines_test.cpp
  model/branch_junctions_test.cpp
  model/junction_fit_test.cpp
  model/narrow_fork_fit_test.cpp
  model/level_set_test.cpp
  model/flow_integrator_test.cpp
  model/velocity_io_test.cpp
  model/flow_phantom_test.cpp
  renderer/camera_test.cpp
  renderer/tile_pool_test.cpp
  renderer/display_test.cpp
  renderer/round_cone_test.cpp
  renderer/screen_primitive_test.cpp
  renderer/tube_simplify_test.cpp
  renderer/footprint_test.cpp
  renderer/coarse_to_fine_test.cpp
  renderer/volume_sampler_test.cpp
  renderer/mip_kernels_test.cpp
  renderer/selective_mip_test.cpp
  renderer/seams_test.cpp
  renderer/annotations_test.cpp
  renderer/block_mip_test.cpp
  renderer/classification_test.cpp
  renderer/composite_cast_test.cpp
  renderer/box_replay_test.cpp
  renderer/rendering_modes_test.cpp
  renderer/vessel_path_test.cpp
  renderer/lumen_profile_test.cpp
  renderer/reformat_test.cpp
  renderer/plaque_test.cpp
  renderer/line_compositing_test.cpp
  renderer/segment_tile_test.cpp
  ui/display_test.cpp
  ui/render_worker_test.cpp
  ui/input_actions_test.cpp
  ui/held_key_releases_test.cpp
  ui/redraw_gate_test.cpp
  ui/session_test.cpp
  ui/file_listing_test.cpp
  ui/vessel_view_state_test.cpp
  ui/screenshot_names_test.cpp
  ui/pick_test.cpp
  app/render_command_test.cpp
  app/malformed_input_test.cpp
  app/extract_command_test.cpp
  app/reformat_command_test.cpp
  app/command_line_test.cpp
  app/flow_command_test.cpp
  scenarios/golden_test.cpp
  scenarios/hard_cases_test.cpp
  scenarios/renderer_stress_test.cpp)
target_include_directories(tubecast_tests PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/support")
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
  add_executable(tubecast_viewer_tests ui/viewer_test.cpp ui/viewer_soak_test.cpp)
  target_include_directories(tubecast_viewer_tests PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/support")
  target_link_libraries(tubecast_viewer_tests PRIVATE PkgConfig::OIIO ZLIB::ZLIB GTest::gtest_main tubecast_warnings)
  target_compile_definitions(tubecast_viewer_tests PRIVATE
    TUBECAST_SHARED_DATA="${TUBECAST_SHARED_DATA}"
    TUBECAST_BINARY="$<TARGET_FILE:tubecast>"
    $<$<BOOL:${TUBECAST_SANITIZE}>:TUBECAST_SANITIZED>)
  add_dependencies(tubecast_viewer_tests tubecast)
  # Each test searches for a free display from its own number: two xvfb-run -a started at the
  # same moment may otherwise take the same one, and each test's xdotool then finds the other's
  # window.
  set(display 140)
  foreach(name DrivenByXdotool KeepsGoingThroughFaults RenderingModes ExtractsATreeFromClicks VesselViewsFollowTheCursor RightClickMenuAndCtrlClick FileBrowserAndSessions PlaysFlow PlaysFlowThroughATreeOfTheLumen RandomInputSoak)
    add_test(NAME Viewer.${name}
      COMMAND ${XVFB_RUN} -a -n ${display} -s "-screen 0 1280x1024x24" $<TARGET_FILE:tubecast_viewer_tests> --gtest_filter=Viewer.${name})
    set_tests_properties(Viewer.${name} PROPERTIES TIMEOUT 300)
    math(EXPR display "${display} + 10")
  endforeach()
endif()

# The layout rules of docs/architecture.md: includes follow the rooms, functions fit on a screen.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME Layout.IncludesFollowTheRoomsAndFunctionsFitOnAScreen COMMAND ${Python3_EXECUTABLE} "${PROJECT_SOURCE_DIR}/scripts/check-layout")

# Every fuzz target replayed over its corpus.
add_subdirectory(fuzz)

# Kernel microbenchmarks (built with the tests so they keep compiling; not run by ctest).
find_package(benchmark REQUIRED)
add_executable(tubecast_kernels benchmarks/kernels_benchmark.cpp)
target_link_libraries(tubecast_kernels PRIVATE tubecast_renderer tubecast_model benchmark::benchmark tubecast_warnings)
target_include_directories(tubecast_kernels PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/support")
target_compile_definitions(tubecast_kernels PRIVATE TUBECAST_SHARED_DATA="${TUBECAST_SHARED_DATA}")
