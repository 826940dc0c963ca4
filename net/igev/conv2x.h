#pragma once
#include "net/igev/basic_conv.h"

namespace bidacl::net::igev {

// IGEV's Conv2x (BatchNorm: spx_2_gru) and Conv2x_IN (InstanceNorm: the feature
// up-sampling path, spx_2) with deconv and concat, the only form the release uses:
// `conv1` ConvTranspose2d in→out 4×4/2 + norm + LeakyReLU, concatenated as [up, skip]
// (skip of `out` channels), `conv2` BasicConv 2·out→2·out 3×3. Inputs divisible by 32
// make the shapes match, so the release's nearest resize never applies (refused here).
class Conv2x {
 public:
  Conv2x(ocl::Runtime& rt, const ParamScope& scope, int in, int out, BlockNorm norm);
  // x (N,in,h,w), skip (N,out,2h,2w) → (N,2·out,2h,2w).
  ocl::Tensor forward(ocl::Queue& q, const ocl::Tensor& x, const ocl::Tensor& skip) const;

 private:
  int out_;
  BasicConv conv1_, conv2_;
};

}  // namespace bidacl::net::igev
