#pragma once
#include "net/raft_family/residual_block.h"

namespace bidacl::net {

struct BasicEncoderConfig {
  NormKind norm = NormKind::Instance;
  int stemStride = 2;    // conv1 7×7: 2 in RAFT and BiDAStereo, 1 in RAFT-Stereo (n_downsample 2)
  int layer3Stride = 2;  // 1 in BiDAStereo (its features stay at 1/4)
  int outputDim = 256;   // conv2 1×1 128→outputDim
  Skip skip = Skip::Projection;
};

// RAFT's BasicEncoder (third_party/RAFT/core/extractor.py): conv1 7×7 3→64, norm1, ReLU; layer1 64 s1, layer2 96 s2,
// layer3 128; conv2 1×1 128→outputDim. Keys `conv1`, `norm1`, `layer{1,2,3}.{0,1}`, `conv2`.
// Input: images normalised to −1..1, N items (instance norm is per item, so batching the
// two images of a pair is exact; for the batch kinds, see NormKind).
class BasicEncoder {
 public:
  BasicEncoder(ocl::Runtime& rt, const ParamScope& scope, const BasicEncoderConfig& config);
  ocl::Tensor forward(ocl::Queue& q, const ocl::Tensor& images) const;

 private:
  ConvNorm conv1_;
  ResidualLayer layer1_, layer2_, layer3_;
  ops::Conv2d conv2_;
};

}  // namespace bidacl::net
