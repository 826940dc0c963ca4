#pragma once
#include "net/checkpoint/weight_source.h"
#include "net/ops/conv.h"

namespace bidacl::net {
using checkpoint::ParamScope;

// The `flow_head` of RAFT, RAFT-Stereo and SEA-RAFT: conv2(ReLU(conv1(net))), 3×3 convs
// in→hidden→out. `kept` < out keeps only the first `kept` output channels (RAFT-Stereo
// sets Δy to 0, so it needs Δx alone); the whole weight is still declared and read.
class FlowHead {
 public:
  FlowHead(ocl::Runtime& rt, const ParamScope& scope, int in, int hidden, int out, int kept = -1);
  int outChannels() const { return conv2_.outChannels(); }
  // out = head(net) + residual; residual may be out itself (flow += Δ in place).
  ::cl::Event forward(ocl::Queue& q, const ocl::Tensor& net, const ocl::Tensor& out,
                      const ocl::Tensor* residual = nullptr, const ocl::Events& wait = {}) const;

 private:
  ops::Conv2d conv1_, conv2_;
};

// The convex-upsampling mask head (RAFT's and RAFT-Stereo's `mask`, SEA-RAFT's
// `upsample_weight`): 0.25·(`2` conv1×1(ReLU(`0` conv3×3(net)))), 9·rate² channels. The 0.25
// is folded into the last conv (a power of two: exact).
class MaskHead {
 public:
  MaskHead(ocl::Runtime& rt, const ParamScope& scope, int in, int hidden, int rate);
  ocl::Tensor forward(ocl::Queue& q, const ocl::Tensor& net) const;

 private:
  ops::Conv2d conv0_, conv2_;
};

}  // namespace bidacl::net
