#include "net/bidastabilizer/residual_blocks_with_input_conv.h"

#include <string>

#include "net/conv_params.h"

namespace bidacl::net {

ResidualBlockNoBN::ResidualBlockNoBN(ocl::Runtime& rt, const ParamScope& scope, int channels)
    : channels_(channels),
      conv1_(loadConv2d(rt, scope.sub("conv1"), channels, channels, 3)),
      conv2_(loadConv2d(rt, scope.sub("conv2"), channels, channels, 3)) {}

::cl::Event ResidualBlockNoBN::forward(ocl::Queue& q, const ocl::Tensor& x) const {
  ocl::Tensor t(x.runtime(), {x.dim(0), channels_, x.dim(2), x.dim(3)});
  conv1_.forward(q, x, t, ops::Act::ReLU);
  return conv2_.forward(q, t, x, ops::Act::None, &x);
}

ResidualBlocksWithInputConv::ResidualBlocksWithInputConv(ocl::Runtime& rt, const ParamScope& scope, int in, int out,
                                                         int blocks)
    : input_(loadConv2d(rt, scope.sub("main.0"), in, out, 3)) {
  for (int k = 0; k < blocks; ++k) blocks_.emplace_back(rt, scope.sub("main.2." + std::to_string(k)), out);
}

::cl::Event ResidualBlocksWithInputConv::forward(ocl::Queue& q, const ocl::Tensor& x, const ocl::Tensor& out) const {
  ::cl::Event e = input_.forward(q, x, out, ops::Act::LeakyReLU01);
  for (const auto& b : blocks_) e = b.forward(q, out);
  return e;
}

}  // namespace bidacl::net
