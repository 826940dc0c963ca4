#pragma once
#include <vector>

#include "net/checkpoint/weight_source.h"
#include "net/ops/conv.h"

namespace bidacl::net {
using checkpoint::ParamScope;

// A PyTorch convolution's parameters as its module scope serves them: `weight`
// (out, in/groups, kh, kw) and `bias` (out). Networks that fold a constant into a layer
// (a sign, a per-channel gain) change these before building the ops::Conv2d.
struct ConvParams {
  ref::HostTensor weight, bias;
  // weight and bias of output channel o multiplied by factor[o] (a single factor: all).
  ConvParams& scaleOutputs(const std::vector<float>& factor);
  ConvParams& scaleOutputs(float factor) { return scaleOutputs(std::vector<float>{factor}); }
};
ConvParams convParams(const ParamScope& scope, int in, int out, int kh, int kw, int groups = 1);

// nn.Conv2d(in, out, kernel, padding=kernel//2, bias=True) with the given stride/groups.
ops::Conv2d loadConv2d(ocl::Runtime& rt, const ParamScope& scope, int in, int out, int kernel,
                       ops::Conv2dOptions opt = {});

}  // namespace bidacl::net
