#pragma once
#include <vector>

#include "cl/runtime.h"

namespace bidacl::net {

// The feature maps of a window's frames, (C,h,w) each: one (T,C,h,w) tensor when a
// window computes them together, or one tensor per frame when the executor computes
// each frame in its own node (frames two windows share are then held once, and a
// window holds no copy of them).
class FrameFeatures {
 public:
  FrameFeatures() = default;
  FrameFeatures(ocl::Tensor all);  // (T,C,h,w); implicit, so a stacked tensor serves as is
  explicit FrameFeatures(std::vector<ocl::Tensor> frames);  // each (1,C,h,w), one shape

  int frames() const { return static_cast<int>(all_.empty() ? list_.size() : all_.dim(0)); }
  // (C,h,w) of every frame.
  int64_t channels() const { return frame(0).dim(1); }
  int64_t height() const { return frame(0).dim(2); }
  int64_t width() const { return frame(0).dim(3); }

  // Frames [t0, t0+n) as one (n,C,h,w) tensor: a view where they are stored together (or
  // n = 1), else gathered into a new tensor on q.
  ocl::Tensor range(ocl::Queue& q, int t0, int n) const;

 private:
  ocl::Tensor frame(int t) const { return all_.empty() ? list_.at(t) : all_.items(t, 1); }
  ocl::Tensor all_;
  std::vector<ocl::Tensor> list_;
};

}  // namespace bidacl::net
