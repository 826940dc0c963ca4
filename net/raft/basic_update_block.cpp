#include "net/raft/basic_update_block.h"

namespace bidacl::net::raft {

BasicUpdateBlock::BasicUpdateBlock(ocl::Runtime& rt, const ParamScope& scope, int corrChannels)
    : encoder_(rt, scope.sub("encoder"), {corrChannels, 256, 192, 128, 64}),
      gru_(rt, scope.sub("gru"), kHidden, kContext + kMotion),
      flowHead_(rt, scope.sub("flow_head"), kHidden, 256, 2),
      mask_(rt, scope.sub("mask"), kHidden, 256, 8) {}

::cl::Event BasicUpdateBlock::forward(ocl::Queue& q, const ocl::Tensor& h, const ocl::Tensor& hx,
                                      const ocl::Tensor& corr, const ocl::Tensor& flow,
                                      const ocl::Events& wait) const {
  encoder_.forward(q, corr, flow, hx.channels(kHidden + kContext, kMotion), wait);
  gru_.forward(q, h, hx);
  return flowHead_.forward(q, h, flow, &flow);
}

}  // namespace bidacl::net::raft
