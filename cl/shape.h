#pragma once
#include <cstdint>
#include <string>
#include <vector>

namespace bidacl::ocl {

// A tensor's dimensions, outermost first. Its own header, free of OpenCL, because the
// host tensors of the references and of the weights (net/reference/host_tensor.h) use it
// as much as the device tensors do.
using Shape = std::vector<int64_t>;
std::string shapeString(const Shape& s);  // "(2,3,4)"
int64_t shapeCount(const Shape& s);       // the product of the dimensions

}  // namespace bidacl::ocl
