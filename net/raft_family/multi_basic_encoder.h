#pragma once
#include <array>
#include <vector>

#include "net/raft_family/residual_block.h"

namespace bidacl::net {

// RAFT-Stereo's context network `cnet` (batch norm, eval), also IGEV-Stereo's (SPEC §5,
// SPEC-IGEV §6), for n_downsample 2 and 3 GRU levels of 128: stride-1 stem conv1 7×7 3→64
// + norm1 + ReLU, layer1 64 s1, layer2 96 s2, layer3 128 s2 → 1/4; heads
// outputs04.{0,1} = [ResidualBlock 128, conv3×3] at 1/4; layer4 128 s2 → outputs08.{0,1} at
// 1/8; layer5 128 s2 → the 1/16 heads, plain conv3×3s. Head 0 initialises the hidden
// state (tanh), head 1 is the context (ReLU); outputs are returned before either.
class MultiBasicEncoder {
 public:
  MultiBasicEncoder(ocl::Runtime& rt, const ParamScope& scope, NormKind norm = NormKind::BatchEval);
  // image: (1,3,H,W) normalised to −1..1, H and W divisible by 16.
  // Result [level][head], levels 1/4, 1/8, 1/16, each (1,128,h,w).
  std::array<std::array<ocl::Tensor, 2>, 3> forward(ocl::Queue& q, const ocl::Tensor& image) const;

 private:
  struct Head {
    std::optional<ResidualBlock> block;
    ops::Conv2d conv;
  };
  static Head head(ocl::Runtime& rt, const ParamScope& scope, NormKind norm, bool withBlock);
  ConvNorm conv1_;
  ResidualLayer layer1_, layer2_, layer3_, layer4_, layer5_;
  std::array<Head, 2> out04_, out08_, out16_;
};

}  // namespace bidacl::net
