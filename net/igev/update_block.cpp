#include "net/igev/update_block.h"

#include "net/conv_params.h"
#include "net/ops/elementwise.h"
#include "net/ops/pool.h"
#include "net/ops/resize.h"

namespace bidacl::net::igev {
namespace {
const ops::PoolParams kPool2x = ops::PoolParams::square(3, 2, 1);  // count_include_pad: divisor 9
}  // namespace

MotionEncoder::MotionEncoder(ocl::Runtime& rt, const ParamScope& scope, int geoChannels)
    : convc1_(loadConv2d(rt, scope.sub("convc1"), geoChannels, 64, 1)),
      convc2_(loadConv2d(rt, scope.sub("convc2"), 64, 64, 3)),
      convd1_(loadConv2d(rt, scope.sub("convd1"), 1, 64, 7)),
      convd2_(loadConv2d(rt, scope.sub("convd2"), 64, 64, 3)),
      conv_(loadConv2d(rt, scope.sub("conv"), 128, 127, 3)) {}

void MotionEncoder::forward(ocl::Queue& q, const ocl::Tensor& disp, const ocl::Tensor& geo,
                            const ocl::Tensor& motion) const {
  ocl::Runtime& rt = *q.runtime;
  const int64_t h = disp.dim(2), w = disp.dim(3);
  ocl::Tensor c1(rt, {1, 64, h, w}), d1(rt, {1, 64, h, w}), cat(rt, {1, 128, h, w});
  convc1_.forward(q, geo, c1, ops::Act::ReLU);
  convc2_.forward(q, c1, cat.channels(0, 64), ops::Act::ReLU);
  convd1_.forward(q, disp, d1, ops::Act::ReLU);
  convd2_.forward(q, d1, cat.channels(64, 64), ops::Act::ReLU);
  conv_.forward(q, cat, motion.channels(0, 127), ops::Act::ReLU);
  ops::copy(q, disp, motion.channels(127, 1));
}

UpdateBlock::UpdateBlock(ocl::Runtime& rt, const ParamScope& scope, int geoChannels)
    : encoder_(rt, scope.sub("encoder"), geoChannels),
      gru04_(rt, scope.sub("gru04"), 128, 128 + 128),
      gru08_(rt, scope.sub("gru08"), 128, 128 + 128),
      gru16_(rt, scope.sub("gru16"), 128, 128),
      dispHead1_(loadConv2d(rt, scope.sub("disp_head.conv1"), 128, 256, 3)),
      dispHead2_(loadConv2d(rt, scope.sub("disp_head.conv2"), 256, 1, 3)),
      maskFeat_(loadConv2d(rt, scope.sub("mask_feat_4.0"), 128, 32, 3)) {}

void UpdateBlock::step(ocl::Queue& q, GruLevels& levels, const ocl::Tensor& geo, const ocl::Tensor& disp,
                       const ocl::Tensor& maskFeat) const {
  ocl::Runtime& rt = *q.runtime;
  auto& net = levels.net;
  const auto inputOf = [&](const net::ConvGRU& gru, const ocl::Tensor& h) {
    return ocl::Tensor(rt, {1, gru.hidden() + gru.input(), h.dim(2), h.dim(3)});
  };
  // gru16: x = pool2x(h1).
  ocl::Tensor hx16 = inputOf(gru16_, net[2]);
  ops::avgPool(q, net[1], hx16.channels(128, 128), kPool2x);
  gru16_.forward(q, net[2], hx16, &levels.context[2]);
  // gru08: x = [pool2x(h0), interp(h2 → h1)], with the new h2.
  ocl::Tensor hx08 = inputOf(gru08_, net[1]);
  ops::avgPool(q, net[0], hx08.channels(128, 128), kPool2x);
  ops::resizeBilinear(q, net[2], hx08.channels(256, 128), true);
  gru08_.forward(q, net[1], hx08, &levels.context[1]);
  // gru04: x = [motion, interp(h1 → h0)], with the new h1.
  ocl::Tensor hx04 = inputOf(gru04_, net[0]);
  encoder_.forward(q, disp, geo, hx04.channels(128, 128));
  ops::resizeBilinear(q, net[1], hx04.channels(256, 128), true);
  gru04_.forward(q, net[0], hx04, &levels.context[0]);

  ocl::Tensor head(rt, {1, 256, net[0].dim(2), net[0].dim(3)});
  dispHead1_.forward(q, net[0], head, ops::Act::ReLU);
  dispHead2_.forward(q, head, disp, ops::Act::None, &disp);
  maskFeat_.forward(q, net[0], maskFeat, ops::Act::ReLU);
}

}  // namespace bidacl::net::igev
