cmake_minimum_required(VERSION 3.25)
project(mmocap VERSION 0.1.0 LANGUAGES C CXX
        DESCRIPTION "Gait pattern-aware displacement estimation for inertial lower-body motion capture")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(MMOCAP_WERROR "Treat compiler warnings in mmocap's own targets as errors" OFF)
option(MMOCAP_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(MMOCAP_BUILD_TESTS "Build the GoogleTest suite" ON)
option(MMOCAP_BUILD_BENCHMARKS "Build the Google Benchmark programs under bench/" ON)
option(MMOCAP_BUILD_PYTHON "Build the Python module (python/; pybind11 and numpy from Debian)" ON)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(FastFloat REQUIRED)
find_package(fmt REQUIRED)
find_package(HDF5 REQUIRED COMPONENTS C)

# Warnings and sanitizers are set per target, never globally (docs/STYLE.md, item 12).
function(mmocap_target_options target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)
  if(MMOCAP_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
  if(MMOCAP_SANITIZE)
    target_compile_options(${target} PUBLIC -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
    target_link_options(${target} PUBLIC -fsanitize=address,undefined)
  endif()
endfunction()

# The library, as targets that show the architecture (docs/ARCHITECTURE.md). One folder per stage under
# src/mmocap/; each target globs its folders, so a new file in a folder joins its target:
#   mmocap::estimator  core, calibration, orientation, kinematics, gait, displacement, pipeline (Eigen only, no I/O)
#   mmocap::io         readers and writers (HDF5, JSON, CSV, BVH)             -> estimator
#   mmocap::simulation the IMU simulator (plans, BVH-driven motion)           -> io, estimator
#   mmocap::evaluation error metrics against truth                            -> estimator
#   mmocap::report     SVG/HTML reports, reproduce's tables                   -> all of the above
#   mmocap::mmocap     everything (an INTERFACE umbrella)
# cmake/check_layers.cmake fails the build when a file includes a header of a higher layer.
set(MMOCAP_SRC ${CMAKE_CURRENT_SOURCE_DIR}/src/mmocap)
function(mmocap_library name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "" "FOLDERS")
  set(sources)
  foreach(folder ${arg_FOLDERS})
    file(GLOB folder_sources CONFIGURE_DEPENDS ${MMOCAP_SRC}/${folder}/*.cpp)
    list(APPEND sources ${folder_sources})
  endforeach()
  add_library(mmocap_${name} ${sources})
  add_library(mmocap::${name} ALIAS mmocap_${name})
  # Position-independent so that a shared module (the Python extension, python/) can link the static libraries.
  set_target_properties(mmocap_${name} PROPERTIES EXPORT_NAME ${name} POSITION_INDEPENDENT_CODE ON)
  target_include_directories(mmocap_${name} PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/src>
                                                   $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  add_dependencies(mmocap_${name} mmocap_layers)
  mmocap_target_options(mmocap_${name})
endfunction()

include(GNUInstallDirs)
add_custom_target(mmocap_layers ALL
  COMMAND ${CMAKE_COMMAND} -DROOT=${CMAKE_CURRENT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/check_layers.cmake
  COMMENT "Checking that no file includes a header of a higher layer" VERBATIM)

mmocap_library(estimator FOLDERS core calibration orientation kinematics gait displacement pipeline)
target_link_libraries(mmocap_estimator PUBLIC Eigen3::Eigen PRIVATE fmt::fmt)
target_compile_definitions(mmocap_estimator PUBLIC MMOCAP_VERSION="${PROJECT_VERSION}")

mmocap_library(io FOLDERS io)
target_include_directories(mmocap_io SYSTEM PRIVATE ${HDF5_INCLUDE_DIRS})
# nlohmann_json and fast_float are header-only: the installed package does not need them.
target_link_libraries(mmocap_io PUBLIC mmocap::estimator PRIVATE fmt::fmt $<BUILD_INTERFACE:nlohmann_json::nlohmann_json>
                      $<BUILD_INTERFACE:FastFloat::fast_float> ${HDF5_C_LIBRARIES})

mmocap_library(simulation FOLDERS simulation)
target_link_libraries(mmocap_simulation PUBLIC mmocap::io mmocap::estimator PRIVATE fmt::fmt)

mmocap_library(evaluation FOLDERS evaluation)
target_link_libraries(mmocap_evaluation PUBLIC mmocap::estimator PRIVATE fmt::fmt)

mmocap_library(report FOLDERS report)
target_link_libraries(mmocap_report PUBLIC mmocap::simulation mmocap::evaluation mmocap::io mmocap::estimator
                      PRIVATE fmt::fmt $<BUILD_INTERFACE:nlohmann_json::nlohmann_json>)

add_library(mmocap INTERFACE)
add_library(mmocap::mmocap ALIAS mmocap)
target_link_libraries(mmocap INTERFACE mmocap::report mmocap::simulation mmocap::evaluation mmocap::io
                      mmocap::estimator fmt::fmt)

# The command line: a thin layer that parses into config structs and calls the library.
file(GLOB MMOCAP_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/app/*.cpp)
add_executable(mmocap_cli ${MMOCAP_APP_SOURCES})
set_target_properties(mmocap_cli PROPERTIES OUTPUT_NAME mmocap)
target_link_libraries(mmocap_cli PRIVATE mmocap::report mmocap::simulation mmocap::evaluation mmocap::io mmocap::estimator
                      CLI11::CLI11 fmt::fmt)
mmocap_target_options(mmocap_cli)
# reproduce's BVH-driven experiments read the shared BVH files unless told otherwise.
get_filename_component(MMOCAP_DEFAULT_BVH_DIR "${CMAKE_SOURCE_DIR}/../shared/data/bvh" ABSOLUTE)
target_compile_definitions(mmocap_cli PRIVATE MMOCAP_DEFAULT_BVH_DIR="${MMOCAP_DEFAULT_BVH_DIR}")

# cmake --install: headers, libraries and the CMake package (find_package(mmocap) -> mmocap::estimator, ...).
install(TARGETS mmocap_estimator mmocap_io mmocap_simulation mmocap_evaluation mmocap_report mmocap
        EXPORT mmocapTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS mmocap_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${MMOCAP_SRC} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} FILES_MATCHING PATTERN "*.hpp")
set(MMOCAP_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/mmocap)
install(EXPORT mmocapTargets NAMESPACE mmocap:: DESTINATION ${MMOCAP_CMAKE_DIR})
include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/mmocapConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/mmocapConfig.cmake
                              INSTALL_DESTINATION ${MMOCAP_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/mmocapConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/mmocapConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/mmocapConfigVersion.cmake
        DESTINATION ${MMOCAP_CMAKE_DIR})

if(MMOCAP_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(MMOCAP_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
# The Python module is left out of the sanitizer build: an extension would need the sanitizer runtime preloaded
# into python3.
if(MMOCAP_BUILD_PYTHON AND NOT MMOCAP_SANITIZE)
  add_subdirectory(python)
endif()
