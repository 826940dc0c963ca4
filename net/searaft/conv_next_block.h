#pragma once
#include "net/checkpoint/weight_source.h"
#include "net/ops/conv.h"

namespace bidacl::net {
using checkpoint::ParamScope;

// SEA-RAFT's ConvNextBlock (`update_block.refine.<k>`, third_party/SEA-RAFT/core/layer.py):
//   u = LayerNorm_c(dwconv 7×7 depthwise(x)); v = x + gamma·pwconv2(GELU(pwconv1(u)));
//   out = final 1×1(v).
// pwconv1/2 are Linear layers on channels (1×1 convs here); gamma is folded into pwconv2.
class ConvNextBlock {
 public:
  ConvNextBlock(ocl::Runtime& rt, const ParamScope& scope, int dim = 384, int outputDim = 128);
  // x (N, dim, h, w) and out (N, outputDim, h, w), either may be a view. out is written
  // last, from v, so it may be a channel range of x itself (the update block writes the
  // new hidden state over the old one that way).
  ::cl::Event forward(ocl::Queue& q, const ocl::Tensor& x, const ocl::Tensor& out) const;

 private:
  int dim_, hidden_;
  ops::Conv2d dwconv_;
  ocl::Tensor normWeight_, normBias_;
  ops::Conv2d pwconv1_, pwconv2_, final_;
};

}  // namespace bidacl::net
