#pragma once
#include "net/checkpoint/weight_source.h"
#include "net/ops/conv.h"

namespace bidacl::net {
using checkpoint::ParamScope;

// SEA-RAFT's two-conv heads, nn.Sequential(conv3×3 in→hidden, ReLU, conv k×k hidden→out)
// with keys `.0` and `.2`: `flow_head` (k 3, 6 outputs: Δflow 2, info 4) and
// `upsample_weight` (k 1, 576 mask channels, scaled by 0.25 in the release's forward —
// folded into `.2` here, exactly, as 0.25 is a power of two).
class ConvHead {
 public:
  ConvHead(ocl::Runtime& rt, const ParamScope& scope, int in, int hidden, int out, int secondKernel,
           float outputScale = 1.f);
  // x (N, in, h, w) → out (N, out, h, w); either may be a view.
  ::cl::Event forward(ocl::Queue& q, const ocl::Tensor& x, const ocl::Tensor& out) const;
  int outChannels() const { return second_.outChannels(); }

 private:
  int hidden_;
  ops::Conv2d first_, second_;
};

}  // namespace bidacl::net
