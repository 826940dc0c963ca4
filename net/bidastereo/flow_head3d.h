#pragma once
#include "net/checkpoint/weight_source.h"
#include "net/ops/conv.h"

namespace bidacl::net {
using checkpoint::ParamScope;

// `update_block.flow_head` (models/core/update.py, FlowHead3D): Δ = conv2(ReLU(conv1(net))), Conv3d 3×3×3
// 128→256→2 over B,C,T,H,W (so each frame's update sees its neighbours' states).
class FlowHead3D {
 public:
  FlowHead3D(ocl::Runtime& rt, const ParamScope& scope);
  // net (1,128,T,h,w), hidden (1,256,T,h,w) overwritten, delta (1,2,T,h,w).
  void forward(ocl::Queue& q, const ocl::Tensor& net, const ocl::Tensor& hidden, const ocl::Tensor& delta) const;

 private:
  ops::Conv3d conv1_, conv2_;
};

}  // namespace bidacl::net
