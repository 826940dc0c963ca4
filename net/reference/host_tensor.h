#pragma once
#include <cstdint>
#include <utility>
#include <vector>

#include "cl/shape.h"

namespace bidacl::ref {

// A dense float32 host tensor in C order: the input and output of the CPU reference
// implementations that every OpenCL op is checked against.
struct HostTensor {
  ocl::Shape shape;
  std::vector<float> data;

  HostTensor() = default;
  explicit HostTensor(ocl::Shape s, float value = 0.f)
      : shape(std::move(s)), data(static_cast<size_t>(ocl::shapeCount(shape)), value) {}
  HostTensor(ocl::Shape s, std::vector<float> d) : shape(std::move(s)), data(std::move(d)) {}

  int64_t dim(int i) const { return shape.at(i < 0 ? shape.size() + i : i); }
  int64_t count() const { return static_cast<int64_t>(data.size()); }
  float& at(int64_t i) { return data[static_cast<size_t>(i)]; }
  float at(int64_t i) const { return data[static_cast<size_t>(i)]; }
  // NCHW element access.
  float& operator()(int64_t n, int64_t c, int64_t y, int64_t x) {
    return data[static_cast<size_t>(((n * shape[1] + c) * shape[2] + y) * shape[3] + x)];
  }
  float operator()(int64_t n, int64_t c, int64_t y, int64_t x) const {
    return data[static_cast<size_t>(((n * shape[1] + c) * shape[2] + y) * shape[3] + x)];
  }
};

}  // namespace bidacl::ref
