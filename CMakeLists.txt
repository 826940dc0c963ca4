cmake_minimum_required(VERSION 3.25)
project(bidacl VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

# OFF builds the engine alone (cl/, net/, kernels/, `bidacl selftest|devices|inspect`, the
# network benchmarks) with a C++17 compiler, CMake, OpenCL, zlib and two header-only
# libraries (nlohmann-json, CLI11): for accelerator machines that have nothing else.
option(BIDACL_VIDEO "build the video layer (OpenCV), every command, the Python module and the tests" ON)
# The main job builds the tool alone (-DBIDACL_TESTS=OFF), so it needs none of the test
# packages (tools/setup versus tools/setup --test).
option(BIDACL_TESTS "build the tests and benchmarks (tools/setup --test installs what they need)" ON)
include(cmake/dependencies.cmake)
include(cmake/sanitize.cmake)

# Kernel sources are compiled into the binary so the tool runs from any directory.
file(GLOB BIDACL_KERNELS CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/kernels/*.cl)
set(BIDACL_KERNEL_CPP ${CMAKE_BINARY_DIR}/generated/kernel_sources.cpp)
string(REPLACE ";" "|" BIDACL_KERNEL_LIST "${BIDACL_KERNELS}")
add_custom_command(
  OUTPUT ${BIDACL_KERNEL_CPP}
  COMMAND ${CMAKE_COMMAND} -DOUT=${BIDACL_KERNEL_CPP} -DSOURCES=${BIDACL_KERNEL_LIST}
          -P ${CMAKE_SOURCE_DIR}/cmake/embed_kernels.cmake
  DEPENDS ${BIDACL_KERNELS} ${CMAKE_SOURCE_DIR}/cmake/embed_kernels.cmake
  COMMENT "Embedding OpenCL kernels" VERBATIM)

# bidacl_core: the engine (cl/, net/, the kernels: OpenCL and zlib only) and, with
# BIDACL_VIDEO, the video layer.
set(BIDACL_LIB_GLOBS ${CMAKE_SOURCE_DIR}/cl/*.cpp ${CMAKE_SOURCE_DIR}/net/*.cpp)
if(BIDACL_VIDEO)
  list(APPEND BIDACL_LIB_GLOBS ${CMAKE_SOURCE_DIR}/video/*.cpp)
endif()
file(GLOB_RECURSE BIDACL_LIB_SOURCES CONFIGURE_DEPENDS ${BIDACL_LIB_GLOBS})
list(FILTER BIDACL_LIB_SOURCES EXCLUDE REGEX "/video/cli/")
add_library(bidacl_core STATIC ${BIDACL_LIB_SOURCES} ${BIDACL_KERNEL_CPP})
target_include_directories(bidacl_core PUBLIC ${CMAKE_SOURCE_DIR})
target_compile_definitions(bidacl_core PUBLIC CL_HPP_TARGET_OPENCL_VERSION=120
  CL_HPP_MINIMUM_OPENCL_VERSION=120 CL_TARGET_OPENCL_VERSION=120)
target_compile_options(bidacl_core PRIVATE -Wall -Wextra)
target_link_libraries(bidacl_core PUBLIC OpenCL::OpenCL ZLIB::ZLIB Threads::Threads nlohmann_json::nlohmann_json)
if(BIDACL_VIDEO)
  target_link_libraries(bidacl_core PUBLIC ${OpenCV_LIBS})
  target_include_directories(bidacl_core SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
  file(GLOB BIDACL_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/video/cli/*.cpp)
else()
  # The commands that need only the engine, with the two plain-C++ guards they use
  # (interrupt clean-up, output paths).
  set(BIDACL_CLI_SOURCES cli/main.cpp cli/args.cpp cli/cmd_devices.cpp cli/cmd_selftest.cpp cli/cmd_inspect.cpp
                         io/interrupt.cpp io/output_guard.cpp)
  list(TRANSFORM BIDACL_CLI_SOURCES PREPEND ${CMAKE_SOURCE_DIR}/video/)
endif()
add_executable(bidacl ${BIDACL_CLI_SOURCES})
# CLI11 (header-only) parses and checks the options; only video/cli/args.cpp includes it.
target_link_libraries(bidacl PRIVATE bidacl_core CLI11::CLI11)
# The two sources that list the commands and the op cases.
set_source_files_properties(${CMAKE_SOURCE_DIR}/video/cli/main.cpp ${CMAKE_SOURCE_DIR}/video/cli/cmd_selftest.cpp
                            PROPERTIES COMPILE_DEFINITIONS BIDACL_VIDEO=$<BOOL:${BIDACL_VIDEO}>)

if(BIDACL_TESTS)
  add_subdirectory(bench)
  if(BIDACL_VIDEO)
    enable_testing()
    add_subdirectory(tests)
  endif()
endif()
if(BIDACL_VIDEO)
  add_subdirectory(python)
endif()
