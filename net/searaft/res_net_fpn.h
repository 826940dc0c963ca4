#pragma once
#include "net/raft_family/residual_block.h"

namespace bidacl::net {

// SEA-RAFT's ResNetFPN encoder (resnet18 layout, third_party/SEA-RAFT/core/extractor.py), its `cnet` (6 input channels:
// the image pair) and `fnet` (3): conv1 7×7 s2 + bn1 + ReLU; layer1 64 s1, layer2 128 s2,
// layer3 256 s2 (BasicBlocks with norms `bn1/2/3`); final_conv 1×1 256→256, no norm.
class ResNetFPN {
 public:
  ResNetFPN(ocl::Runtime& rt, const ParamScope& scope, int inChannels, NormKind norm);
  // images (N, inChannels, H, W) normalised to −1..1 (a view is fine) → (N, 256, H/8, W/8).
  // With NormKind::BatchStatistics the statistics are those of all N items: the release
  // calls it on one image (fnet) or one pair (cnet) at a time, so N must be 1 then.
  ocl::Tensor forward(ocl::Queue& q, const ocl::Tensor& images) const;

 private:
  NormKind norm_;
  ConvNorm conv1_;
  ResidualLayer layer1_, layer2_, layer3_;
  ops::Conv2d finalConv_;
};

}  // namespace bidacl::net
