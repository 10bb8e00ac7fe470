# The scene model: volumes, vessel trees, their readers and writers, the built-in phantom.
# Depends on nothing of ours. ITK is confined to io/itk_volume_io.cpp (its own object library)
# so that no other file sees ITK's headers.
# The transfer-function presets of assets/ are built in.
set(PRESETS_HEADER "${CMAKE_CURRENT_BINARY_DIR}/generated/embedded_presets.h")
tubecast_embed_text("${PRESETS_HEADER}"
  "kPresetCta=${PROJECT_SOURCE_DIR}/assets/transfer_functions/cta.json"
  "kPresetTofMra=${PROJECT_SOURCE_DIR}/assets/transfer_functions/tof-mra.json"
  "kPresetBone=${PROJECT_SOURCE_DIR}/assets/transfer_functions/bone.json")

if(NOT TUBECAST_FUZZ)
add_library(tubecast_model_itk OBJECT io/itk_volume_io.cpp extraction/image_filters.cpp extraction/streamed_vesselness.cpp extraction/mask_filters.cpp extraction/level_set.cpp extraction/junction_fit.cpp extraction/junction_model.cpp extraction/narrow_fork_fit.cpp flow/float_image_io.cpp)
target_link_libraries(tubecast_model_itk PRIVATE ${ITK_LIBRARIES} glm::glm tubecast_warnings)
target_include_directories(tubecast_model_itk SYSTEM PRIVATE ${ITK_INCLUDE_DIRS})
target_include_directories(tubecast_model_itk PRIVATE ${PROJECT_SOURCE_DIR})
set_target_properties(tubecast_model_itk PROPERTIES POSITION_INDEPENDENT_CODE ON)
# ITK 5.2's own headers offset a null pointer in BinaryContourImageFilter's neighbourhood
# iterator (reached through the Maurer distance map and the dilation); UBSan's pointer-overflow
# check stops there. That check is left out for these two files only: the rest of UBSan, and
# ASan, still cover them.
if(TUBECAST_SANITIZE)
  set_source_files_properties(extraction/image_filters.cpp extraction/streamed_vesselness.cpp extraction/mask_filters.cpp extraction/level_set.cpp PROPERTIES COMPILE_OPTIONS "-fno-sanitize=pointer-overflow")
endif()
endif()

add_library(tubecast_model STATIC
  load_limits.cpp
  volume.cpp
  vessel_tree.cpp
  centerline_tree_builder.cpp
  tubes_frame.cpp
  phantom.cpp
  tree_rasterizer.cpp
  lumen_section.cpp
  cerebral_tree.cpp
  space_colonization.cpp
  wall_profile.cpp
  stenosis_phantom.cpp
  coronary_phantom.cpp
  io/file_access.cpp
  io/encoded_data.cpp
  io/metaimage_io.cpp
  io/volume_io.cpp
  io/tree_io.cpp
  io/tre_io.cpp
  io/swc_io.cpp
  io/vtp_io.cpp
  io/vtk_arrays.cpp
  io/vtk_legacy_io.cpp
  scene_loader.cpp
  transfer_function.cpp
  vessel_histogram.cpp
  visibility.cpp
  transfer_presets.cpp
  extraction/thinning.cpp
  extraction/skeleton_tree.cpp
  extraction/extract.cpp
  extraction/mra_mask.cpp
  extraction/centerline_correction.cpp
  extraction/axis_lines.cpp
  extraction/branch_junctions.cpp
  extraction/tree_evaluation.cpp
  flow/velocity_field.cpp
  flow/velocity_io.cpp
  flow/flow_mask.cpp
  flow/particles.cpp
  flow/flow_lines.cpp
  flow/tmip.cpp
  flow/flow_phantom.cpp
  flow/flow_phantom_io.cpp
  "${PRESETS_HEADER}")
target_include_directories(tubecast_model PRIVATE "${CMAKE_CURRENT_BINARY_DIR}/generated")
# Debian's ITK headers accept only g++; the clang fuzz build links just the parsers, which do not
# use ITK, so it leaves the ITK objects out.
if(NOT TUBECAST_FUZZ)
  target_sources(tubecast_model PRIVATE $<TARGET_OBJECTS:tubecast_model_itk>)
endif()
target_include_directories(tubecast_model PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(tubecast_model PUBLIC glm::glm PRIVATE nlohmann_json::nlohmann_json ${ITK_LIBRARIES} ZLIB::ZLIB EXPAT::EXPAT Threads::Threads tubecast_warnings)
