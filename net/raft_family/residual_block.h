#pragma once
#include <optional>
#include <string>

#include "net/raft_family/conv_norm.h"

namespace bidacl::net {

// When a residual block projects its skip connection with `downsample` (conv 1×1 + norm).
enum class Skip {
  Projection,  // RAFT, RAFT-Stereo, SEA-RAFT, IGEV's cnet: only for stride ≠ 1 or in ≠ out
  Always,      // BiDAStereo's encoder (models/core/extractor.py): always, even at stride 1 with equal channels
};

// RAFT's ResidualBlock (third_party/RAFT/core/extractor.py), also SEA-RAFT's ResNetFPN BasicBlock:
//   y = ReLU(n2(conv2(ReLU(n1(conv1_s(x)))))), out = ReLU(skip + y).
// Norm keys are `<normPrefix>1/2/3` ("norm" in RAFT, "bn" in SEA-RAFT). Where the skip is
// projected and the norm has state, the state dict lists that norm twice, as
// `<normPrefix>3.*` and `downsample.1.*`: one module, loaded in that order
// (docs/release-conventions.md#shared-state-dict-keys).
class ResidualBlock {
 public:
  ResidualBlock(ocl::Runtime& rt, const ParamScope& scope, int in, int out, int stride, NormKind norm,
                const std::string& normPrefix = "norm", Skip skip = Skip::Projection);

  ocl::Shape outputShape(const ocl::Shape& input) const { return conv1_.outputShape(input); }
  ocl::Tensor forward(ocl::Queue& q, const ocl::Tensor& x) const;

 private:
  ConvNorm conv1_, conv2_;
  std::optional<ConvNorm> downsample_;
};

// A `layerN` of two ResidualBlocks, the first carrying the stride.
class ResidualLayer {
 public:
  ResidualLayer(ocl::Runtime& rt, const ParamScope& scope, int in, int out, int stride, NormKind norm,
                const std::string& normPrefix = "norm", Skip skip = Skip::Projection);
  ocl::Tensor forward(ocl::Queue& q, const ocl::Tensor& x) const;

 private:
  ResidualBlock first_, second_;
};

}  // namespace bidacl::net
