#include "net/raftstereo/basic_multi_update_block.h"

#include "net/ops/pool.h"
#include "net/ops/resize.h"

namespace bidacl::net {
namespace {

constexpr int H = BasicMultiUpdateBlock::kHidden;

// F.avg_pool2d(x, 3, stride=2, padding=1): pool2x of the release.
::cl::Event pool2x(ocl::Queue& q, const ocl::Tensor& x, const ocl::Tensor& out) {
  return ops::avgPool(q, x, out, ops::PoolParams::square(3, 2, 1));
}

// interp: bilinear, align_corners=True, to the finer level's size.
::cl::Event interp(ocl::Queue& q, const ocl::Tensor& x, const ocl::Tensor& out) {
  return ops::resizeBilinear(q, x, out, true);
}

}  // namespace

BasicMultiUpdateBlock::Buffers BasicMultiUpdateBlock::Buffers::make(ocl::Runtime& rt,
                                                                    const std::array<ocl::Tensor, 3>& hidden) {
  Buffers b;
  const int inputs[3] = {H + kMotion + H, H + H + H, H + H};
  for (int l = 0; l < 3; ++l) b.hx[l] = ocl::Tensor(rt, {1, inputs[l], hidden[l].dim(2), hidden[l].dim(3)});
  return b;
}

BasicMultiUpdateBlock::BasicMultiUpdateBlock(ocl::Runtime& rt, const ParamScope& scope, int corrChannels)
    : encoder_(rt, scope.sub("encoder"), {corrChannels, 64, 64, 64, 64}),
      gru08_(rt, scope.sub("gru08"), H, kMotion + H),
      gru16_(rt, scope.sub("gru16"), H, H + H),
      gru32_(rt, scope.sub("gru32"), H, H),
      flowHead_(rt, scope.sub("flow_head"), H, 256, 2, 1),
      mask_(rt, scope.sub("mask"), H, 256, 4) {}

::cl::Event BasicMultiUpdateBlock::forward(ocl::Queue& q, const std::array<ocl::Tensor, 3>& hidden,
                                           const Buffers& buffers, const std::array<ocl::Tensor, 3>& context,
                                           const ocl::Tensor& corr, const ocl::Tensor& flow) const {
  const auto& hx = buffers.hx;
  pool2x(q, hidden[1], hx[2].channels(H, H));
  gru32_.forward(q, hidden[2], hx[2], &context[2]);

  pool2x(q, hidden[0], hx[1].channels(H, H));
  interp(q, hidden[2], hx[1].channels(2 * H, H));
  gru16_.forward(q, hidden[1], hx[1], &context[1]);

  encoder_.forward(q, corr, flow, hx[0].channels(H, kMotion));
  interp(q, hidden[1], hx[0].channels(H + kMotion, H));
  gru08_.forward(q, hidden[0], hx[0], &context[0]);

  const ocl::Tensor dx = flow.channels(0, 1);
  return flowHead_.forward(q, hidden[0], dx, &dx);
}

}  // namespace bidacl::net
