# Every dependency is a Debian 12 package; a missing one stops configuration with the
# package to install (tools/setup installs them all).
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
# The engine alone (BIDACL_VIDEO=OFF) needs nothing more than OpenCL and zlib.
if(BIDACL_VIDEO)
  find_package(CLBlast QUIET)
  bidacl_require(CLBlast_FOUND "libclblast-dev")
  find_package(OpenCV QUIET COMPONENTS core imgproc imgcodecs videoio calib3d video)
  bidacl_require(OpenCV_FOUND "libopencv-dev")
  find_package(Eigen3 QUIET NO_MODULE)
  bidacl_require(Eigen3_FOUND "libeigen3-dev")
  find_package(doctest QUIET)
  bidacl_require(doctest_FOUND "doctest-dev")
endif()
find_package(ZLIB QUIET)
bidacl_require(ZLIB_FOUND "zlib1g-dev")
find_package(Threads REQUIRED)
