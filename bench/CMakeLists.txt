find_package(benchmark REQUIRED)

# One benchmark program per file: bench/<name>.cpp -> mmocap_bench_<name>.
file(GLOB MMOCAP_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
# ckf_bank lanes the filters with x86's SSE2 / AVX intrinsics: elsewhere it is left out.
if(NOT CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64|i[3-6]86)$")
  list(FILTER MMOCAP_BENCH_SOURCES EXCLUDE REGEX "/ckf_bank\\.cpp$")
endif()
foreach(src ${MMOCAP_BENCH_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(mmocap_bench_${name} ${src})
  target_link_libraries(mmocap_bench_${name} PRIVATE mmocap::mmocap benchmark::benchmark_main)
  get_filename_component(shared_data "${CMAKE_SOURCE_DIR}/../shared/data" ABSOLUTE)
  target_compile_definitions(mmocap_bench_${name} PRIVATE MMOCAP_SHARED_DATA="${shared_data}")
  mmocap_target_options(mmocap_bench_${name})
endforeach()

# Not a benchmark: draws the measurements of `scripts/scaling.sh BUILD` (docs/PERFORMANCE.md).
add_executable(mmocap_scaling_figure figures/scaling_figure.cpp)
target_link_libraries(mmocap_scaling_figure PRIVATE mmocap::mmocap CLI11::CLI11 fmt::fmt)
mmocap_target_options(mmocap_scaling_figure)

# Not a benchmark: hashes of the filters' and the streamed pipeline's outputs, to compare two builds to the bit.
add_executable(mmocap_output_hash tools/output_hash.cpp)
target_link_libraries(mmocap_output_hash PRIVATE mmocap::mmocap)
get_filename_component(shared_data "${CMAKE_SOURCE_DIR}/../shared/data" ABSOLUTE)
target_compile_definitions(mmocap_output_hash PRIVATE MMOCAP_SHARED_DATA="${shared_data}")
mmocap_target_options(mmocap_output_hash)
