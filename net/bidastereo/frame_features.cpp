#include "net/bidastereo/frame_features.h"

#include <stdexcept>

#include "net/ops/copy.h"

namespace bidacl::net {

FrameFeatures::FrameFeatures(ocl::Tensor all) : all_(std::move(all)) {
  if (all_.rank() != 4 || all_.dim(0) < 1)
    throw std::invalid_argument("frame features must be (T,C,h,w), got " + ocl::shapeString(all_.shape()));
}

FrameFeatures::FrameFeatures(std::vector<ocl::Tensor> frames) : list_(std::move(frames)) {
  if (list_.empty()) throw std::invalid_argument("frame features of no frames");
  for (const ocl::Tensor& f : list_)
    if (f.rank() != 4 || f.dim(0) != 1 || f.shape() != list_.front().shape())
      throw std::invalid_argument("per-frame features must share one (1,C,h,w) shape, got " +
                                  ocl::shapeString(f.shape()) + " and " + ocl::shapeString(list_.front().shape()));
}

ocl::Tensor FrameFeatures::range(ocl::Queue& q, int t0, int n) const {
  if (t0 < 0 || n < 1 || t0 + n > frames())
    throw std::out_of_range("frames [" + std::to_string(t0) + ", " + std::to_string(t0 + n) + ") of " +
                            std::to_string(frames()));
  if (!all_.empty()) return all_.items(t0, n);
  if (n == 1) return list_[t0];
  ocl::Tensor out(*q.runtime, {n, channels(), height(), width()});
  for (int i = 0; i < n; ++i) ops::copy(q, list_[t0 + i], out.items(i, 1));
  return out;
}

}  // namespace bidacl::net
