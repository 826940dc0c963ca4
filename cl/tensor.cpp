#include "cl/tensor.h"

#include <stdexcept>

#include "cl/error.h"
#include "cl/runtime.h"

namespace bidacl::ocl {

Tensor::Tensor(Runtime& rt, Shape shape) : runtime_(&rt), shape_(std::move(shape)) {
  for (auto d : shape_)
    if (d <= 0) throw std::invalid_argument("tensor shape " + shapeString(shape_) + " has an empty or negative dimension");
  storage_ = rt.pool().acquire(static_cast<size_t>(count()) * sizeof(float));
  batchStride_ = itemCount();
}

int64_t Tensor::itemCount() const {
  if (shape_.empty()) return 1;
  return count() / shape_[0];
}

Tensor Tensor::channels(int64_t c0, int64_t n) const {
  if (rank() < 2 || c0 < 0 || n <= 0 || c0 + n > shape_[1])
    throw std::invalid_argument("channel view [" + std::to_string(c0) + ", " + std::to_string(c0 + n) +
                                ") of tensor " + shapeString(shape_));
  Tensor v = *this;
  const int64_t plane = itemCount() / shape_[1];
  v.offset_ += c0 * plane;
  v.shape_[1] = n;
  return v;
}

Tensor Tensor::items(int64_t n0, int64_t n) const {
  if (rank() < 1 || n0 < 0 || n <= 0 || n0 + n > shape_[0])
    throw std::invalid_argument("item view [" + std::to_string(n0) + ", " + std::to_string(n0 + n) +
                                ") of tensor " + shapeString(shape_));
  Tensor v = *this;
  v.offset_ += n0 * batchStride_;
  v.shape_[0] = n;
  return v;
}

Tensor Tensor::reshaped(Shape shape) const {
  if (shapeCount(shape) != count())
    throw std::invalid_argument("reshape of " + shapeString(shape_) + " to " + shapeString(shape));
  if (!contiguous()) throw std::invalid_argument("reshape of a strided view " + shapeString(shape_));
  Tensor v = *this;
  v.shape_ = std::move(shape);
  v.batchStride_ = v.itemCount();
  return v;
}

// Transfers are enqueued non-blocking and then waited on: on PoCL a blocking transfer
// whose queue waits for another queue spins for seconds (measured: 36 s instead of 0.4 s).
void Tensor::upload(Queue& q, const float* data) const {
  // A contiguous tensor is one transfer (a 1-D tensor has one-element items: per-item
  // writes made uploading a conv's weights take minutes).
  const size_t item = static_cast<size_t>(contiguous() ? count() : itemCount());
  const size_t items = contiguous() ? 1 : static_cast<size_t>(shape_[0]);
  Events wait, done;
  storage_->takeHazards(wait);
  for (size_t n = 0; n < items; ++n) {
    ::cl::Event e;
    check(q.queue.enqueueWriteBuffer(storage_->buffer(), CL_FALSE,
                                     (offset_ + n * batchStride_) * sizeof(float), item * sizeof(float),
                                     data + n * item, wait.empty() ? nullptr : &wait, &e),
          "clEnqueueWriteBuffer", "", runtime_->device().name);
    storage_->recordUse(e);
    done.push_back(e);
    wait.clear();
  }
  check(::cl::WaitForEvents(done), "clWaitForEvents", "", runtime_->device().name);
}

void Tensor::upload(Queue& q, const std::vector<float>& data) const {
  if (static_cast<int64_t>(data.size()) != count())
    throw std::invalid_argument("upload of " + std::to_string(data.size()) + " values into tensor " +
                                shapeString(shape_));
  upload(q, data.data());
}

std::vector<float> Tensor::download(Queue& q, const Events& wait) const {
  std::vector<float> out(static_cast<size_t>(count()));
  const size_t item = static_cast<size_t>(contiguous() ? count() : itemCount());
  const size_t items = contiguous() ? 1 : static_cast<size_t>(shape_[0]);
  Events done;
  for (size_t n = 0; n < items; ++n) {
    ::cl::Event e;
    check(q.queue.enqueueReadBuffer(storage_->buffer(), CL_FALSE, (offset_ + n * batchStride_) * sizeof(float),
                                    item * sizeof(float), out.data() + n * item,
                                    n == 0 && !wait.empty() ? &wait : nullptr, &e),
          "clEnqueueReadBuffer", "", runtime_->device().name);
    done.push_back(e);
  }
  check(::cl::WaitForEvents(done), "clWaitForEvents", "", runtime_->device().name);
  return out;
}

}  // namespace bidacl::ocl
