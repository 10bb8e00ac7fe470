cmake_minimum_required(VERSION 3.25)
# ITK's CMake config needs the C language enabled as well.
project(tubecast VERSION 0.1.0 LANGUAGES C CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(TUBECAST_BUILD_TESTS "Build the GoogleTest suite" ON)
option(TUBECAST_BUILD_UI "Build the GLFW/ImGui window" ON)
option(TUBECAST_WARNINGS_AS_ERRORS "Treat compiler warnings as errors (CI)" OFF)
option(TUBECAST_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(TUBECAST_TSAN "Build with ThreadSanitizer (scripts/tsan)" OFF)
option(TUBECAST_FUZZ "Build the libFuzzer targets only (clang; see scripts/fuzz)" OFF)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")
# Link-time optimisation lets the per-pixel tests inline across files (screen primitive ->
# round cone -> footprint tile loop).
include(CheckIPOSupported)
check_ipo_supported(RESULT TUBECAST_IPO OUTPUT TUBECAST_IPO_ERROR)
if(TUBECAST_IPO AND NOT TUBECAST_SANITIZE AND NOT TUBECAST_TSAN AND NOT TUBECAST_FUZZ)
  set(CMAKE_INTERPROCEDURAL_OPTIMIZATION_RELEASE ON)
endif()

# tubecast_embed_text(HEADER NAME=FILE ...): HEADER holds each FILE as a raw string literal NAME
# (shaders, preset JSON), regenerated when a file changes.
function(tubecast_embed_text header)
  set(deps "")
  foreach(pair IN LISTS ARGN)
    string(REPLACE "=" ";" parts "${pair}")
    list(GET parts 1 path)
    list(APPEND deps "${path}")
  endforeach()
  string(REPLACE ";" "|" files "${ARGN}")
  add_custom_command(OUTPUT "${header}"
    COMMAND ${CMAKE_COMMAND} "-DOUTPUT=${header}" "-DFILES=${files}" -P "${PROJECT_SOURCE_DIR}/scripts/embed_text.cmake"
    DEPENDS ${deps} "${PROJECT_SOURCE_DIR}/scripts/embed_text.cmake"
    COMMENT "Embedding ${header}" VERBATIM)
endfunction()

# Warnings apply to our targets only (third-party headers are included as SYSTEM).
add_library(tubecast_warnings INTERFACE)
target_compile_options(tubecast_warnings INTERFACE -Wall -Wextra -Wpedantic
  $<$<BOOL:${TUBECAST_WARNINGS_AS_ERRORS}>:-Werror>
  # Reproducible floating point for golden images: no fused multiply-add contraction.
  -ffp-contract=off)
if(TUBECAST_SANITIZE)
  target_compile_options(tubecast_warnings INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  target_link_options(tubecast_warnings INTERFACE -fsanitize=address,undefined)
endif()
if(TUBECAST_TSAN)
  target_compile_options(tubecast_warnings INTERFACE -fsanitize=thread -fno-omit-frame-pointer)
  target_link_options(tubecast_warnings INTERFACE -fsanitize=thread)
endif()
if(TUBECAST_FUZZ)
  # Coverage instrumentation for libFuzzer in all our code; the fuzz executables add the driver.
  target_compile_options(tubecast_warnings INTERFACE -fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  target_link_options(tubecast_warnings INTERFACE -fsanitize=address,undefined)
endif()

find_package(Threads REQUIRED)
find_package(ZLIB REQUIRED)
find_package(EXPAT REQUIRED)
find_package(glm REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
# OpenImageIO's CMake config names an OpenCV include folder Debian does not install; use pkg-config.
find_package(PkgConfig REQUIRED)
pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO)
find_package(ITK 5.2 REQUIRED COMPONENTS ITKCommon ITKIOImageBase ITKIOMeta ITKIONIFTI ITKIONRRD ITKIOGDCM
  ITKImageFeature ITKRegionGrowing ITKDistanceMap ITKLevelSets ITKSmoothing)

add_subdirectory(model)
add_subdirectory(renderer)
add_subdirectory(ui)
add_subdirectory(app)

if(TUBECAST_FUZZ)
  add_subdirectory(tests/fuzz)
elseif(TUBECAST_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
