find_package(GTest REQUIRED)
include(GoogleTest)

# Tests may read the shared real recordings; the path is handed to them so they do not guess.
get_filename_component(MMOCAP_SHARED_DATA "${CMAKE_SOURCE_DIR}/../shared/data" ABSOLUTE)
set(MMOCAP_TEST_FIXTURES "${CMAKE_CURRENT_SOURCE_DIR}/fixtures")

# One test program per pipeline stage: tests/<stage>/*.cpp -> mmocap_test_<stage>.
file(GLOB MMOCAP_TEST_DIRS LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir ${MMOCAP_TEST_DIRS})
  if(NOT IS_DIRECTORY ${dir})
    continue()
  endif()
  get_filename_component(stage ${dir} NAME)
  if(stage STREQUAL "fixtures")
    continue()
  endif()
  file(GLOB stage_sources CONFIGURE_DEPENDS ${dir}/*.cpp)
  if(NOT stage_sources)
    continue()
  endif()
  add_executable(mmocap_test_${stage} ${stage_sources})
  target_link_libraries(mmocap_test_${stage} PRIVATE mmocap::mmocap GTest::gtest_main GTest::gmock)
  target_include_directories(mmocap_test_${stage} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(mmocap_test_${stage} PRIVATE
    MMOCAP_DEFAULT_SHARED_DATA="${MMOCAP_SHARED_DATA}"
    MMOCAP_TEST_FIXTURES="${MMOCAP_TEST_FIXTURES}"
    MMOCAP_CLI="$<TARGET_FILE:mmocap_cli>")
  add_dependencies(mmocap_test_${stage} mmocap_cli)
  mmocap_target_options(mmocap_test_${stage})
  # A stage with dependencies of its own names them in tests/<stage>/deps.cmake.
  if(EXISTS ${dir}/deps.cmake)
    set(MMOCAP_TEST_TARGET mmocap_test_${stage})
    include(${dir}/deps.cmake)
  endif()
  gtest_discover_tests(mmocap_test_${stage} TEST_PREFIX "${stage}." DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endforeach()

# The SharedData tests fail, not skip, where MMOCAP_SHARED_DATA names a folder that is not there
# (tests/test_paths.hpp): one stage's run with such a folder must print that failure.
add_test(NAME shared_data.TestsFailWhereRequiredDataAreMissing
         COMMAND mmocap_test_real_walk --gtest_filter=*SharedData*)
set_tests_properties(shared_data.TestsFailWhereRequiredDataAreMissing PROPERTIES
  ENVIRONMENT "MMOCAP_SHARED_DATA=${CMAKE_CURRENT_BINARY_DIR}/no-shared-data"
  PASS_REGULAR_EXPRESSION "no-shared-data: no such folder.*FAILED TEST")
