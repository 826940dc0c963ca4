# Every dependency is a Debian 12 package; a missing one stops configuration with the
# package to install (tools/setup installs the tool's, tools/setup --test the tests' too).
function(bidacl_require found package)
  if(NOT ${found})
    message(FATAL_ERROR "bidacl: missing dependency; install the Debian package '${package}' "
                        "(apt-get install ${package}, or run tools/setup)")
  endif()
endfunction()

find_package(OpenCL QUIET)
bidacl_require(OpenCL_FOUND "ocl-icd-opencl-dev")
find_file(BIDACL_OPENCL_HPP CL/opencl.hpp)
bidacl_require(BIDACL_OPENCL_HPP "opencl-clhpp-headers")
find_package(nlohmann_json 3.11 QUIET)
bidacl_require(nlohmann_json_FOUND "nlohmann-json3-dev")
find_package(CLI11 2.1 QUIET CONFIG)
bidacl_require(CLI11_FOUND "libcli11-dev")
# The engine alone (BIDACL_VIDEO=OFF) needs nothing more than OpenCL, zlib and the two
# header-only libraries above.
if(BIDACL_VIDEO)
  find_package(OpenCV QUIET COMPONENTS core imgproc imgcodecs videoio calib3d video)
  bidacl_require(OpenCV_FOUND "libopencv-dev")
endif()
if(BIDACL_TESTS AND BIDACL_VIDEO)
  find_package(doctest QUIET)
  bidacl_require(doctest_FOUND "doctest-dev")
endif()
find_package(ZLIB QUIET)
bidacl_require(ZLIB_FOUND "zlib1g-dev")
find_package(Threads REQUIRED)
