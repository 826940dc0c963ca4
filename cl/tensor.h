#pragma once
#include <cstdint>
#include <initializer_list>
#include <memory>
#include <string>
#include <vector>

#include "cl/buffer_pool.h"
#include "cl/shape.h"

namespace bidacl::ocl {

class Runtime;
struct Queue;

// A float32 device tensor: NCHW (or N,C,T,H,W), dense in every dimension but the first.
// `batchStride` (elements between consecutive n) is C·H·W for a plain tensor and larger
// for a channel-range view of a wider tensor, so a concat can be written in place by its
// producers. Kernels receive (buffer, offset) and, where they accept views, the stride.
class Tensor {
 public:
  Tensor() = default;
  Tensor(Runtime& rt, Shape shape);

  const Shape& shape() const { return shape_; }
  int64_t dim(int i) const { return shape_.at(i < 0 ? shape_.size() + i : i); }
  int rank() const { return static_cast<int>(shape_.size()); }
  int64_t count() const { return shapeCount(shape_); }
  int64_t offset() const { return offset_; }
  int64_t batchStride() const { return batchStride_; }
  int64_t itemCount() const;  // elements of one batch item: count() / N
  bool contiguous() const { return shape_.empty() || shape_[0] <= 1 || batchStride_ == itemCount(); }
  bool empty() const { return !storage_; }
  const ::cl::Buffer& buffer() const { return storage_->buffer(); }
  DeviceBuffer& storage() const { return *storage_; }
  Runtime& runtime() const { return *runtime_; }

  // Channels [c0, c0+n) of dimension 1, sharing storage.
  Tensor channels(int64_t c0, int64_t n) const;
  // Items [n0, n0+n) of dimension 0, sharing storage.
  Tensor items(int64_t n0, int64_t n) const;
  // The same elements with another shape; the tensor must be contiguous.
  Tensor reshaped(Shape shape) const;

  // Blocking host transfers (in C order of the shape).
  void upload(Queue& q, const float* data) const;
  void upload(Queue& q, const std::vector<float>& data) const;
  std::vector<float> download(Queue& q, const Events& wait = {}) const;

 private:
  Runtime* runtime_ = nullptr;
  std::shared_ptr<DeviceBuffer> storage_;
  Shape shape_;
  int64_t offset_ = 0;
  int64_t batchStride_ = 0;
};

}  // namespace bidacl::ocl
