# The Python module `bidacl` (pybind11, NumPy), built for Debian's /usr/bin/python3,
# and its tests, which call it beside the bidacl tool on the same frames.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module)
find_package(pybind11 CONFIG QUIET)
if(NOT Python3_FOUND OR NOT pybind11_FOUND)
  # The suite must not pass by skipping the module's test, so with the tests on it is required.
  if(BIDACL_TESTS)
    message(FATAL_ERROR "bidacl: the Python module needs pybind11-dev, python3-dev, python3-numpy (tools/setup --test)")
  endif()
  message(STATUS "bidacl: the Python module is not built (tools/setup --test installs pybind11-dev, python3-dev, python3-numpy)")
  return()
endif()

# A shared module links the core in: its objects must be position independent.
set_property(TARGET bidacl_core PROPERTY POSITION_INDEPENDENT_CODE ON)

pybind11_add_module(bidacl_python NO_EXTRAS module.cpp arrays.cpp progress_relay.cpp runtimes.cpp)
set_target_properties(bidacl_python PROPERTIES OUTPUT_NAME bidacl LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python)
target_link_libraries(bidacl_python PRIVATE bidacl_core)
target_compile_definitions(bidacl_python PRIVATE BIDACL_VERSION="${PROJECT_VERSION}")
target_compile_options(bidacl_python PRIVATE -Wall -Wextra)

if(BIDACL_TESTS)
  add_test(NAME test_python COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/tests/test_python.py -v)
  set_tests_properties(test_python PROPERTIES TIMEOUT 900
    ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;BIDACL_TOOL=$<TARGET_FILE:bidacl>")
  if(BIDACL_SANITIZE)
    # CPython is not built with ASan: its runtime must be loaded before the module.
    set_property(TEST test_python APPEND PROPERTY ENVIRONMENT "LD_PRELOAD=${BIDACL_ASAN_PRELOAD}" ${BIDACL_SANITIZE_ENV})
  endif()
endif()
