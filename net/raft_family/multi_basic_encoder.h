#pragma once
#include <array>
#include <optional>

#include "net/raft_family/residual_block.h"

namespace bidacl::net {

// The names of a MultiBasicEncoder's heads at 1/4, 1/8, 1/16: RAFT-Stereo keeps the names
// of its n_downsample 3 configuration (`outputs08`, `outputs16`, `outputs32`), IGEV-Stereo
// renamed them (`outputs04`, `outputs08`, `outputs16`).
enum class MultiEncoderLayout { RaftStereo, Igev };

// RAFT-Stereo's context network `cnet` (batch norm, eval), also IGEV-Stereo's
// (MultiBasicEncoder in third_party/RAFT-Stereo/core/extractor.py and
// third_party/IGEV-Stereo/core/extractor.py), for n_downsample 2 and 3 GRU levels of 128: stride-1 stem conv1 7×7 3→64
// + norm1 + ReLU, layer1 64 s1, layer2 96 s2, layer3 128 s2 → 1/4; two heads
// [ResidualBlock 128, conv3×3] at 1/4; layer4 128 s2 → two such heads at 1/8; layer5 128 s2
// → two plain conv3×3 heads at 1/16. Head 0 initialises the hidden
// state (tanh), head 1 is the context (ReLU); outputs are returned before either.
class MultiBasicEncoder {
 public:
  MultiBasicEncoder(ocl::Runtime& rt, const ParamScope& scope, MultiEncoderLayout layout,
                    NormKind norm = NormKind::BatchEval);
  // image: (1,3,H,W) normalised to −1..1, H and W divisible by 16.
  // Result [level][head], levels 1/4, 1/8, 1/16, each (1,128,h,w).
  std::array<std::array<ocl::Tensor, 2>, 3> forward(ocl::Queue& q, const ocl::Tensor& image) const;

 private:
  struct Head {
    std::optional<ResidualBlock> block;
    ops::Conv2d conv;
    ocl::Tensor forward(ocl::Queue& q, const ocl::Tensor& x) const;
  };
  using Heads = std::array<Head, 2>;
  static Heads heads(ocl::Runtime& rt, const ParamScope& scope, NormKind norm, bool withBlock);
  static std::array<ocl::Tensor, 2> apply(ocl::Queue& q, const Heads& heads, const ocl::Tensor& x);
  ConvNorm conv1_;
  ResidualLayer layer1_, layer2_, layer3_, layer4_, layer5_;
  Heads out04_, out08_, out16_;
};

}  // namespace bidacl::net
