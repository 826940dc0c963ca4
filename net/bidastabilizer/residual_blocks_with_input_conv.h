#pragma once
#include <vector>

#include "net/checkpoint/weight_source.h"
#include "net/ops/conv.h"

namespace bidacl::net {
using checkpoint::ParamScope;

// BasicVSR's ResidualBlockNoBN: x + conv2(ReLU(conv1(x))), 3×3 convs, no scaling.
class ResidualBlockNoBN {
 public:
  ResidualBlockNoBN(ocl::Runtime& rt, const ParamScope& scope, int channels);
  // In place on x (N, channels, h, w), which may be a view.
  ::cl::Event forward(ocl::Queue& q, const ocl::Tensor& x) const;

 private:
  int channels_;
  ops::Conv2d conv1_, conv2_;
};

// BasicVSR's ResidualBlocksWithInputConv (`main.0` conv3×3 in→out + LeakyReLU(0.1), then
// `main.2.<k>` ResidualBlockNoBN × blocks): BiDAStabilizer's `feat_extract` (3→48),
// `backward_resblocks` and `forward_resblocks` (96→48), models/core/bidastabilizer.py.
class ResidualBlocksWithInputConv {
 public:
  ResidualBlocksWithInputConv(ocl::Runtime& rt, const ParamScope& scope, int in, int out = 48, int blocks = 5);
  // x (N, in, h, w) → out (N, out, h, w), views allowed; out must not overlap x.
  ::cl::Event forward(ocl::Queue& q, const ocl::Tensor& x, const ocl::Tensor& out) const;

 private:
  ops::Conv2d input_;
  std::vector<ResidualBlockNoBN> blocks_;
};

}  // namespace bidacl::net
