#pragma once
// The one place the OpenCL C++ bindings are included, so every file agrees on the
// target version (OpenCL 1.2: what PoCL's compiler accepts) and on error handling
// (return codes, checked by bidacl::ocl::check of cl/error.h with the call's name).
#ifndef CL_HPP_TARGET_OPENCL_VERSION
#define CL_HPP_TARGET_OPENCL_VERSION 120
#endif
#ifndef CL_HPP_MINIMUM_OPENCL_VERSION
#define CL_HPP_MINIMUM_OPENCL_VERSION 120
#endif
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wdeprecated-declarations"
#pragma GCC diagnostic ignored "-Wignored-attributes"
#include <CL/opencl.hpp>
#pragma GCC diagnostic pop

#include <vector>

namespace bidacl::ocl {
using Events = std::vector<::cl::Event>;
}
