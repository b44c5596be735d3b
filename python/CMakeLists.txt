# The Python module (docs/SDK.md, "Python"): BUILD_DIR/python/mmocap/ holds the package, its __init__.py and the
# extension _mmocap, so that PYTHONPATH=BUILD_DIR/python, or scripts/python-path.sh once, makes `import mmocap`
# work for the system python3. Debian's python3 (with its numpy), never a python3 first on PATH (a pyenv without
# numpy): pass -DPython3_EXECUTABLE=... to choose another.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 CONFIG REQUIRED)

pybind11_add_module(mmocap_python MODULE NO_EXTRAS bindings.cpp)
set_target_properties(mmocap_python PROPERTIES OUTPUT_NAME _mmocap
                      LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python/mmocap)
target_link_libraries(mmocap_python PRIVATE mmocap::mmocap)
mmocap_target_options(mmocap_python)
file(GLOB MMOCAP_PY_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/mmocap/*.py)
foreach(py ${MMOCAP_PY_FILES})
  get_filename_component(py_name ${py} NAME)
  configure_file(${py} ${CMAKE_BINARY_DIR}/python/mmocap/${py_name} COPYONLY)
endforeach()

if(MMOCAP_BUILD_TESTS)
  # One ctest test runs the whole pytest suite; pytest's exit code 5 (no test collected) fails it like any other.
  get_filename_component(MMOCAP_PY_SHARED_DATA "${CMAKE_SOURCE_DIR}/../shared/data" ABSOLUTE)
  add_test(NAME python.pytest
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  set_tests_properties(python.pytest PROPERTIES TIMEOUT 300
    ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1;PYTHONPATH=${CMAKE_BINARY_DIR}/python;MMOCAP_CLI=$<TARGET_FILE:mmocap_cli>;MMOCAP_DEFAULT_SHARED_DATA=${MMOCAP_PY_SHARED_DATA};MMOCAP_SOURCE_DIR=${CMAKE_SOURCE_DIR}")
endif()
