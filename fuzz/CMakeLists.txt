# libFuzzer harnesses for every reader (docs/RELIABILITY.md). A project of its own, built with clang, so that only
# the sources the readers need (core and io) are compiled with the fuzzer's instrumentation, ASan and UBSan:
#   CC=clang CXX=clang++ cmake -S fuzz -B build-fuzz -G Ninja && cmake --build build-fuzz
# scripts/fuzz.sh builds, makes the seed corpora and runs each harness for a bounded time.
cmake_minimum_required(VERSION 3.25)
project(mmocap_fuzz LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
# -O1 with line tables: what libFuzzer's docs suggest, and much quicker to compile under the sanitizers than -O2 -g
# (the whole build has to fit in CI's fuzz budget, docs/RELIABILITY.md).
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Fuzz CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_FLAGS_FUZZ "-O1 -gline-tables-only")
set(CMAKE_C_FLAGS_FUZZ "-O1 -gline-tables-only")
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "the fuzzers need clang's libFuzzer: configure with CXX=clang++ (Debian: clang, libfuzzer-14-dev)")
endif()

include(CheckCXXSourceCompiles)
set(CMAKE_REQUIRED_FLAGS -fsanitize=fuzzer)
set(CMAKE_REQUIRED_LINK_OPTIONS -fsanitize=fuzzer)
check_cxx_source_compiles("#include <cstddef>
#include <cstdint>
extern \"C\" int LLVMFuzzerTestOneInput(const std::uint8_t*, std::size_t) { return 0; }" MMOCAP_HAVE_LIBFUZZER)
unset(CMAKE_REQUIRED_FLAGS)
unset(CMAKE_REQUIRED_LINK_OPTIONS)
if(NOT MMOCAP_HAVE_LIBFUZZER)
  message(FATAL_ERROR "clang cannot link -fsanitize=fuzzer: install Debian's libfuzzer-14-dev (scripts/install-deps.sh)")
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(FastFloat REQUIRED)
find_package(fmt REQUIRED)
find_package(HDF5 REQUIRED COMPONENTS C)

set(MMOCAP_ROOT ${CMAKE_CURRENT_SOURCE_DIR}/..)
set(sanitizers -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)

# The readers and what they need: core and the io sources below only (no pipeline, no reports, no writers of
# other formats). A reader added to the harnesses adds its source here.
set(io_sources body_json broad_hdf5 bvh bvh_trajectory csv_reader data_quality foot_datasets input_limits mapped_csv
    fixed_decimal output_file recording_csv recording_hdf5 trajectory_csv vicon_csv xsens_mt)
list(TRANSFORM io_sources PREPEND ${MMOCAP_ROOT}/src/mmocap/io/)
list(TRANSFORM io_sources APPEND .cpp)
file(GLOB core_sources CONFIGURE_DEPENDS ${MMOCAP_ROOT}/src/mmocap/core/*.cpp)
add_library(mmocap_io_fuzz STATIC ${core_sources} ${io_sources})
target_include_directories(mmocap_io_fuzz PUBLIC ${MMOCAP_ROOT}/src)
target_include_directories(mmocap_io_fuzz SYSTEM PUBLIC ${HDF5_INCLUDE_DIRS})
target_link_libraries(mmocap_io_fuzz PUBLIC Eigen3::Eigen fmt::fmt nlohmann_json::nlohmann_json FastFloat::fast_float
                      ${HDF5_C_LIBRARIES})
target_compile_definitions(mmocap_io_fuzz PUBLIC MMOCAP_VERSION="fuzz")
target_compile_options(mmocap_io_fuzz PUBLIC ${sanitizers} -fsanitize=fuzzer-no-link)
target_link_options(mmocap_io_fuzz PUBLIC ${sanitizers})

# fuzz_<reader>.cpp -> mmocap_fuzz_<reader>
file(GLOB harnesses CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_*.cpp)
foreach(source ${harnesses})
  get_filename_component(name ${source} NAME_WE)
  add_executable(mmocap_${name} ${source})
  target_link_libraries(mmocap_${name} PRIVATE mmocap_io_fuzz)
  target_compile_options(mmocap_${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(mmocap_${name} PRIVATE -fsanitize=fuzzer)
endforeach()

# Writes the small HDF5 seed (a cut of a BROAD trial); the text seeds are cut by scripts/fuzz.sh.
add_executable(mmocap_fuzz_make_broad_seed make_broad_seed.cpp)
target_link_libraries(mmocap_fuzz_make_broad_seed PRIVATE mmocap_io_fuzz)
target_link_options(mmocap_fuzz_make_broad_seed PRIVATE -fsanitize=fuzzer-no-link)
