#include "net/searaft/basic_update_block.h"

#include <stdexcept>

namespace bidacl::net {

BasicUpdateBlock::BasicUpdateBlock(ocl::Runtime& rt, const ParamScope& scope)
    : encoder_(rt, scope.sub("encoder"), MotionEncoderDims{324, 256, 192, 128, 64}) {
  for (int k = 0; k < 2; ++k)
    refine_.emplace_back(rt, scope.sub("refine." + std::to_string(k)), kHidden + kContext + kMotion, kHidden);
}

void BasicUpdateBlock::forward(ocl::Queue& q, const ocl::Tensor& state, const ocl::Tensor& corr,
                               const ocl::Tensor& flow) const {
  if (state.dim(1) != kHidden + kContext + kMotion)
    throw std::invalid_argument("BasicUpdateBlock: state must have 384 channels, got " +
                                ocl::shapeString(state.shape()));
  encoder_.forward(q, corr, flow, state.channels(kHidden + kContext, kMotion));
  for (const auto& block : refine_) block.forward(q, state, state.channels(0, kHidden));
}

}  // namespace bidacl::net
